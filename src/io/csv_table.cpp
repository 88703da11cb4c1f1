#include "csv_table.hpp"

#include <charconv>
#include <fstream>

#include "orbgpu/io/euroc.hpp"

namespace orbgpu::io::detail {

std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

void for_each_csv_row(const std::filesystem::path& csv,
                      const std::function<void(const CsvRow&)>& on_row) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(csv, error)) {
    throw DatasetError(csv, 0, "file not found");
  }
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw DatasetError(csv, 0, "cannot open file");

  std::string text;
  CsvRow row;
  while (std::getline(in, text)) {
    ++row.line;
    const std::string_view line = trim(text);
    if (line.empty() || line.front() == '#') continue;
    row.fields.clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      row.fields.push_back(trim(line.substr(start, comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    on_row(row);
  }
  if (in.bad()) throw DatasetError(csv, row.line, "read error");
}

void require_fields(const std::filesystem::path& csv, const CsvRow& row, std::size_t count) {
  if (row.fields.size() < count) {
    throw DatasetError(csv, row.line,
                       "expected " + std::to_string(count) + " comma-separated fields, found " +
                           std::to_string(row.fields.size()));
  }
}

std::int64_t parse_int64(const std::filesystem::path& csv, const CsvRow& row, std::size_t field) {
  const std::string_view text = row.fields.at(field);
  std::int64_t value = 0;
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (status != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw DatasetError(csv, row.line,
                       "field " + std::to_string(field + 1) + " is not an integer: '" +
                           std::string(text) + "'");
  }
  return value;
}

double parse_double(const std::filesystem::path& csv, const CsvRow& row, std::size_t field) {
  const std::string_view text = row.fields.at(field);
  double value = 0;
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (status != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw DatasetError(csv, row.line,
                       "field " + std::to_string(field + 1) + " is not a number: '" +
                           std::string(text) + "'");
  }
  return value;
}

}  // namespace orbgpu::io::detail
