#pragma once
// Internal: line-oriented reader for the comma-separated files of EuRoC.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace orbgpu::io::detail {

/// One data row: its fields (trimmed) and where it came from.
struct CsvRow {
  std::vector<std::string_view> fields;
  std::size_t line = 0;
};

/// Calls `on_row` for every non-empty, non-comment ('#') line of `csv`.
/// Throws DatasetError if the file cannot be opened or read.
void for_each_csv_row(const std::filesystem::path& csv,
                      const std::function<void(const CsvRow&)>& on_row);

/// Field parsers; throw DatasetError naming `csv`, the row's line and the field.
std::int64_t parse_int64(const std::filesystem::path& csv, const CsvRow& row, std::size_t field);
double parse_double(const std::filesystem::path& csv, const CsvRow& row, std::size_t field);

/// Throws DatasetError unless the row has at least `count` fields.
void require_fields(const std::filesystem::path& csv, const CsvRow& row, std::size_t count);

std::string_view trim(std::string_view text);

}  // namespace orbgpu::io::detail
