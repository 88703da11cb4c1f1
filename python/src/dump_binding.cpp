// The dump format of orbgpu-extract --dump and the golden files (orbgpu/dump.hpp).
#include <optional>
#include <string>
#include <utility>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "orbgpu/dump.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace orbgpu::python {
namespace {

using Size = std::pair<int, int>;  // (width, height), as the dump header writes it

Features features_of(const nb::handle& keypoints, const nb::handle& descriptors,
                     std::optional<int> mono_count) {
  return features_from_arrays(keypoints, descriptors, mono_count.value_or(-1));
}

}  // namespace

void bind_dump(nb::module_& m) {
  m.def("format_dump", [](const nb::handle& keypoints, const nb::handle& descriptors,
                          const Size& image_size, std::optional<int> mono_count) {
          return format_dump(features_of(keypoints, descriptors, mono_count),
                             cv::Size(image_size.first, image_size.second));
        }, "keypoints"_a, "descriptors"_a, "image_size"_a, "mono_count"_a = nb::none(),
        "The dump text of an extraction (image_size = (width, height); mono_count defaults to "
        "all keypoints), byte for byte what orbgpu-extract --dump writes.");
  m.def("write_dump", [](const std::string& path, const nb::handle& keypoints,
                         const nb::handle& descriptors, const Size& image_size,
                         std::optional<int> mono_count) {
          write_dump(path, features_of(keypoints, descriptors, mono_count),
                     cv::Size(image_size.first, image_size.second));
        }, "path"_a, "keypoints"_a, "descriptors"_a, "image_size"_a, "mono_count"_a = nb::none());
  m.def("read_dump", [](const std::string& path) {
          const Dump d = read_dump(path);
          return nb::make_tuple(keypoints_to_array(d.features.keypoints),
                                descriptors_to_array(d.features.descriptors), d.features.mono_count,
                                nb::make_tuple(d.image_size.width, d.image_size.height));
        }, "path"_a,
        "Reads a dump file: (keypoints, descriptors, mono_count, (width, height)).");
}

}  // namespace orbgpu::python
