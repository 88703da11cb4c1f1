#pragma once
// Internal: the data lines of a text file split into fields, and checked number parsing.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace orbgpu::eval::detail {

struct TextRow {
  std::size_t line = 0;  ///< 1-based
  std::vector<std::string_view> fields;
};

/// Fields are split at commas when the line has one, else at whitespace.
/// Calls `on_row` for every line that is neither blank nor a '#' comment.
/// Throws orbgpu::io::DatasetError if the file is missing, a folder or unreadable.
void for_each_row(const std::filesystem::path& file, const std::function<void(const TextRow&)>& on_row);

/// The first data row, or nothing for a file with none.
std::optional<TextRow> first_row(const std::filesystem::path& file, std::string& storage);

/// A finite number; throws DatasetError naming the file, line and field otherwise.
double parse_number(const std::filesystem::path& file, const TextRow& row, std::size_t field);

/// Throws DatasetError unless the row has exactly (or, if !exact, at least) `count` fields.
void require_fields(const std::filesystem::path& file, const TextRow& row, std::size_t count,
                    bool exact, const char* what);

}  // namespace orbgpu::eval::detail
