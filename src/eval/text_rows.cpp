#include "text_rows.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "orbgpu/io/euroc.hpp"

namespace orbgpu::eval::detail {
namespace {

using io::DatasetError;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

void split(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  if (line.find(',') != std::string_view::npos) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(trim(line.substr(start, comma - start)));
      if (comma == std::string_view::npos) return;
      start = comma + 1;
    }
  }
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
}

// The first line without a UTF-8 byte order mark (editors on Windows write one).
std::string_view without_bom(std::string_view line, std::size_t number) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (number == 1 && line.substr(0, kBom.size()) == kBom) line.remove_prefix(kBom.size());
  return line;
}

std::ifstream open(const std::filesystem::path& file) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) throw DatasetError(file, 0, "is a folder, not a file");
  if (!std::filesystem::exists(file, error)) throw DatasetError(file, 0, "file not found");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DatasetError(file, 0, "cannot open file");
  return in;
}

}  // namespace

void for_each_row(const std::filesystem::path& file, const std::function<void(const TextRow&)>& on_row) {
  std::ifstream in = open(file);
  std::string text;
  TextRow row;
  while (std::getline(in, text)) {
    ++row.line;
    const std::string_view line = trim(without_bom(text, row.line));
    if (line.empty() || line.front() == '#') continue;
    split(line, row.fields);
    on_row(row);
  }
  if (in.bad()) throw DatasetError(file, row.line, "read error");
}

std::optional<TextRow> first_row(const std::filesystem::path& file, std::string& storage) {
  std::ifstream in = open(file);
  TextRow row;
  while (std::getline(in, storage)) {
    ++row.line;
    const std::string_view line = trim(without_bom(storage, row.line));
    if (line.empty() || line.front() == '#') continue;
    split(line, row.fields);
    return row;
  }
  if (in.bad()) throw DatasetError(file, row.line, "read error");
  return std::nullopt;
}

double parse_number(const std::filesystem::path& file, const TextRow& row, std::size_t field) {
  const std::string_view text = row.fields.at(field);
  double value = 0;
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || status != std::errc() || end != text.data() + text.size()) {
    throw DatasetError(file, row.line,
                       "field " + std::to_string(field + 1) + " is not a number: '" + std::string(text) + "'");
  }
  if (!std::isfinite(value)) {
    throw DatasetError(file, row.line,
                       "field " + std::to_string(field + 1) + " is not finite: '" + std::string(text) + "'");
  }
  return value;
}

void require_fields(const std::filesystem::path& file, const TextRow& row, std::size_t count, bool exact,
                    const char* what) {
  const std::size_t found = row.fields.size();
  if (found == count || (!exact && found > count)) return;
  throw DatasetError(file, row.line,
                     std::string(what) + " lines have " + (exact ? "" : "at least ") + std::to_string(count) +
                         " fields, this one has " + std::to_string(found));
}

}  // namespace orbgpu::eval::detail
