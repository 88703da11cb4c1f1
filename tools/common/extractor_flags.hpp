#pragma once
// The extractor flags orbgpu-extract and orbgpu-agree share: --nfeatures, --scale-factor,
// --nlevels, --ini-fast, --min-fast, --lapping A B, --settings and --fused-offsets.
#include <string>
#include <utility>

#include "orbgpu/extractor.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace orbgpu::tools {

class ExtractorFlags {
 public:
  ExtractorFlags() = default;
  ExtractorFlags(const ExtractorFlags&) = delete;  // `app` holds pointers into it
  ExtractorFlags& operator=(const ExtractorFlags&) = delete;

  // Declares the flags on `app`, in the order above; --settings stores its value in
  // `settings_path`. This object and `settings_path` must outlive the parse.
  void add_to(CLI::App& app, std::string& settings_path, const std::string& lapping_help,
              const std::string& settings_help);

  // After the parse: the default ExtractorConfig, with the ORBextractor.* keys of the settings
  // file (if `settings_path` is not empty) on top and the given flags on top of that, validated.
  // Throws ToolError (usage): "--settings: ..." or "invalid extractor settings: ...".
  ExtractorConfig resolve(const std::string& settings_path) const;
  // The --lapping area, LappingArea::none() when not given.
  LappingArea lapping() const;

 private:
  ExtractorConfig values_;  // the values of the flags that are given
  std::pair<int, int> lapping_{0, -1};
  bool fused_offsets_ = false;
  CLI::Option* nfeatures_ = nullptr;
  CLI::Option* scale_factor_ = nullptr;
  CLI::Option* nlevels_ = nullptr;
  CLI::Option* ini_fast_ = nullptr;
  CLI::Option* min_fast_ = nullptr;
  CLI::Option* lapping_opt_ = nullptr;
};

}  // namespace orbgpu::tools
