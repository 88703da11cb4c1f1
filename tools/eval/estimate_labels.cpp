#include "estimate_labels.hpp"

#include <algorithm>

namespace orbgpu::eval_tool {
namespace {

namespace fs = std::filesystem;

fs::path folder_of(const fs::path& file) { return fs::absolute(file).lexically_normal().parent_path(); }

// The deepest folder that holds all of `folders` (component-wise; no file system access).
fs::path common_folder(const std::vector<fs::path>& folders) {
  fs::path common = folders.front();
  for (const fs::path& folder : folders) {
    fs::path shared;
    auto a = common.begin(), b = folder.begin();
    for (; a != common.end() && b != folder.end() && *a == *b; ++a, ++b) shared /= *a;
    common = shared;
  }
  return common;
}

}  // namespace

std::vector<std::string> estimate_labels(const std::vector<fs::path>& paths) {
  std::vector<std::string> labels;
  for (const fs::path& path : paths) labels.push_back(path.filename().string());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::vector<fs::path> folders;  // of the estimates with this one's file name, itself included
    for (const fs::path& other : paths)
      if (other.filename() == paths[i].filename()) folders.push_back(folder_of(other));
    if (folders.size() < 2) continue;
    const fs::path own = folder_of(paths[i]);
    const fs::path relative = own.lexically_relative(common_folder(folders));
    const bool named = !relative.empty() && relative != ".";
    const bool same_file_twice = std::count(folders.begin(), folders.end(), own) > 1;
    labels[i] = named && !same_file_twice ? relative.generic_string() : paths[i].string();
  }
  return labels;
}

}  // namespace orbgpu::eval_tool
