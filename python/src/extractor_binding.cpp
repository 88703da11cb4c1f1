// orbgpu.Extractor: orbgpu::Extractor with NumPy images and results (the GIL is released while
// an extraction runs: py_extractor.hpp).
#include <string>
#include <utility>
#include <vector>

#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "orbgpu/extractor.hpp"
#include "py_extractor.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace orbgpu::python {
namespace {

using Lapping = std::pair<int, int>;

LappingArea lapping_area(const Lapping& l) { return LappingArea{l.first, l.second}; }

DescriptorRounding parse_rounding(const std::string& name) {
  if (name == "separate") return DescriptorRounding::Separate;
  if (name == "fused") return DescriptorRounding::Fused;
  throw std::invalid_argument("orbgpu: rounding must be 'separate' or 'fused', got '" + name + "'");
}

std::string rounding_name(DescriptorRounding r) {
  return r == DescriptorRounding::Fused ? "fused" : "separate";
}

}  // namespace

PyStereoFeatures to_python(const StereoFeatures& s) {
  PyStereoFeatures out;
  out.left = features_to_tuple(s.left);
  out.right = features_to_tuple(s.right);
  out.left_mono_count = s.left.mono_count;
  out.right_mono_count = s.right.mono_count;
  out.u_right = floats_to_array({});  // filled by the calibrated extract_stereo (stereo_binding.cpp)
  out.depth = floats_to_array({});
  out.native = s;
  return out;
}

namespace {

nb::list pyramid_arrays(PyExtractor& self) {
  return levels_to_list(self.run([](Extractor& e) { return deep_copies(e.pyramid()); }));
}

}  // namespace

void bind_extractor(nb::module_& m) {
  m.def("cuda_available", &cuda_available, "Whether a CUDA device is usable (False in builds without CUDA).");

  nb::class_<PyStereoFeatures>(m, "StereoFeatures",
                               "Both images of a pair: left and right are (keypoints, descriptors); "
                               "u_right and depth (float32, one per left keypoint, -1 when unmatched) "
                               "are filled when a calibration was given, else empty.")
      .def_ro("left", &PyStereoFeatures::left)
      .def_ro("right", &PyStereoFeatures::right)
      .def_ro("left_mono_count", &PyStereoFeatures::left_mono_count)
      .def_ro("right_mono_count", &PyStereoFeatures::right_mono_count)
      .def_ro("u_right", &PyStereoFeatures::u_right)
      .def_ro("depth", &PyStereoFeatures::depth);

  nb::class_<PyExtractor> extractor(m, "Extractor",
                          "ORB-SLAM3's ORBextractor, bit for bit, on the reference, portable or cuda backend.");
  extractor
      .def("__init__", [](PyExtractor* self, int nfeatures, float scale_factor, int nlevels,
                          int ini_fast, int min_fast, const std::string& backend,
                          const std::string& rounding) {
             ExtractorConfig config;
             config.nfeatures = nfeatures;
             config.scale_factor = scale_factor;
             config.nlevels = nlevels;
             config.ini_th_fast = ini_fast;
             config.min_th_fast = min_fast;
             config.rounding = parse_rounding(rounding);
             new (self) PyExtractor(config, parse_backend(backend));
           },
           "nfeatures"_a = 1200, "scale_factor"_a = 1.2f, "nlevels"_a = 8, "ini_fast"_a = 20,
           "min_fast"_a = 7, "backend"_a = "reference", "rounding"_a = "separate")
      .def("extract",
           [](PyExtractor& self, const AnyArray& image, const Lapping& lapping) {
             const cv::Mat gray = image_from_array(image, "image");
             const Features f = self.run([&](Extractor& e) { return e.extract(gray, lapping_area(lapping)); });
             self.set_mono_count(f.mono_count);
             return features_to_tuple(f);
           },
           "image"_a, "lapping"_a = Lapping{0, 0},
           "Extracts from a 2-D uint8 array (any strides). Returns (keypoints, descriptors): a "
           "KEYPOINT_DTYPE array in ORB-SLAM3's output order and an (n, 32) uint8 array. "
           "Keypoints with lapping[0] <= x <= lapping[1] come last, in reverse order.")
      .def("extract_stereo",
           [](PyExtractor& self, const AnyArray& left, const AnyArray& right,
              const Lapping& left_lapping, const Lapping& right_lapping) {
             const cv::Mat l = image_from_array(left, "left image");
             const cv::Mat r = image_from_array(right, "right image");
             const StereoFeatures s = self.run([&](Extractor& e) {
               return e.extract_stereo(l, r, lapping_area(left_lapping), lapping_area(right_lapping));
             });
             self.set_mono_count(s.left.mono_count);
             return to_python(s);
           },
           "left"_a, "right"_a, "left_lapping"_a = Lapping{0, 0}, "right_lapping"_a = Lapping{0, 0},
           "Both images of a pair (no matching).")
      .def("pyramid", [](PyExtractor& self) { return pyramid_arrays(self); },
           "The last extracted image's pyramid (copies), as ORB-SLAM3's mvImagePyramid.")
      .def("scale_tables", [](const PyExtractor& e) { return scale_tables_dict(e.extractor().scales()); },
           "The scale tables: a dict of NumPy arrays (scale_factors, inv_scale_factors, sigma2, "
           "inv_sigma2, features_per_level, patch_sizes).")
      .def_prop_ro("mono_count", &PyExtractor::mono_count,
                   "How many keypoints of the last extraction lie outside the lapping area "
                   "(they come first): ORB-SLAM3's return value.")
      .def_prop_ro("backend", [](const PyExtractor& e) { return to_string(e.extractor().backend()); })
      .def_prop_ro("nfeatures", [](const PyExtractor& e) { return e.extractor().config().nfeatures; })
      .def_prop_ro("scale_factor", [](const PyExtractor& e) { return e.extractor().config().scale_factor; })
      .def_prop_ro("nlevels", [](const PyExtractor& e) { return e.extractor().config().nlevels; })
      .def_prop_ro("ini_fast", [](const PyExtractor& e) { return e.extractor().config().ini_th_fast; })
      .def_prop_ro("min_fast", [](const PyExtractor& e) { return e.extractor().config().min_th_fast; })
      .def_prop_ro("rounding", [](const PyExtractor& e) { return rounding_name(e.extractor().config().rounding); })
      .def("__repr__", [](const PyExtractor& e) {
        const ExtractorConfig& c = e.extractor().config();
        return "orbgpu.Extractor(nfeatures=" + std::to_string(c.nfeatures) +
               ", scale_factor=" + std::to_string(c.scale_factor) + ", nlevels=" +
               std::to_string(c.nlevels) + ", ini_fast=" + std::to_string(c.ini_th_fast) +
               ", min_fast=" + std::to_string(c.min_th_fast) + ", backend='" +
               to_string(e.extractor().backend()) + "')";
      });
  bind_stereo_matching(m, extractor);
}

}  // namespace orbgpu::python
