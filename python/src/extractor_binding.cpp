// orbgpu.Extractor: orbgpu::Extractor with NumPy images and results (the GIL is released while
// an extraction runs: py_extractor.hpp).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "orbgpu/extraction_times.hpp"
#include "orbgpu/extractor.hpp"
#include "py_extractor.hpp"
#include "py_values.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace orbgpu::python {
namespace {

using Lapping = std::optional<std::pair<int, int>>;

// None is no lapping area, as in C++ (LappingArea::none()) and orbgpu-extract without --lapping.
LappingArea lapping_area(const Lapping& l) { return l ? LappingArea{l->first, l->second} : LappingArea::none(); }

Backend available_backend(const std::string& name) {
  const Backend backend = parse_backend(name);
#ifdef ORBGPU_WITH_CUDA
  if (backend == Backend::Cuda && !cuda_available())
    throw std::runtime_error("orbgpu: the cuda backend needs a CUDA device, and none is available");
#else
  if (backend == Backend::Cuda)
    throw std::runtime_error(
        "orbgpu: the cuda backend needs a CUDA device, and none is available: this orbgpu was built "
        "without CUDA (pip install . -Ccmake.define.ORBGPU_ENABLE_CUDA=ON builds it)");
#endif
  return backend;
}

constexpr const char* kExtractorDoc = R"(ORB-SLAM3's ORBextractor, bit for bit, on the reference, portable or cuda backend.

Parameters
----------
nfeatures : int
    Features per image, ORBextractor.nFeatures (1 or more).
scale_factor : float
    Scale between pyramid levels, ORBextractor.scaleFactor (above 1; used as float32).
nlevels : int
    Pyramid levels, ORBextractor.nLevels (1 or more).
ini_fast : int
    FAST threshold of every cell, ORBextractor.iniThFAST (0 to 255).
min_fast : int
    FAST threshold of the second pass, ORBextractor.minThFAST (0 to 255), run only in the cells
    where ini_fast found no corner. As in ORB-SLAM3, any value is accepted: one above ini_fast
    is a stricter second pass, which finds no corner where the first found none.
backend : str
    "reference" (OpenCV primitives, the ground truth), "portable" (orbgpu's own arithmetic) or
    "cuda" (the GPU; see cuda_available()).
rounding : str
    "separate" (ORB-SLAM3 built without FMA contraction, the golden dumps) or "fused" (built
    with -march=native on an FMA CPU).

Raises
------
ValueError
    A setting out of range, or an unknown backend or rounding name.
RuntimeError
    backend="cuda" where no CUDA device is available, or the backend fails to start.)";

constexpr const char* kExtractDoc = R"(Extracts ORB features from one image, as ORBextractor::operator() does.

Parameters
----------
image : numpy.ndarray
    A 2-D uint8 array (8-bit gray), any strides, at least 67x67 pixels.
lapping : tuple[int, int] or None
    ORB-SLAM3's lapping area (begin, end): keypoints with begin <= x <= end come last, in
    reverse order. None (the default, as in C++ and orbgpu-extract) is no lapping area.

Returns
-------
tuple[numpy.ndarray, numpy.ndarray]
    (keypoints, descriptors): a KEYPOINT_DTYPE array in ORB-SLAM3's output order and an (n, 32)
    uint8 array, row i describing keypoint i. mono_count then holds ORB-SLAM3's return value.

Raises
------
ValueError
    The image is not a 2-D uint8 array, is empty or smaller than 67x67.
RuntimeError
    A CUDA failure (backend "cuda").)";

constexpr const char* kExtractStereoDoc = R"(Extracts both images of a pair (no matching; pass a StereoCalibration to match).

Parameters
----------
left, right : numpy.ndarray
    2-D uint8 arrays of equal size.
left_lapping, right_lapping : tuple[int, int] or None
    Each image's lapping area, as in extract(); None (the default) is none.

Returns
-------
StereoFeatures
    left and right as (keypoints, descriptors); u_right and depth empty.

Raises
------
ValueError
    An image that is not a 2-D uint8 array, or images of unequal size.
RuntimeError
    A CUDA failure (backend "cuda").)";

constexpr const char* kExtractStereoTimedDoc = R"(extract_stereo(left, right, left_lapping, right_lapping), timed: the same features and
where the call's time went.

Parameters
----------
left, right : numpy.ndarray
    2-D uint8 arrays of equal size.
left_lapping, right_lapping : tuple[int, int] or None
    Each image's lapping area, as in extract(); None (the default) is none.

Returns
-------
tuple[StereoFeatures, ExtractionTimes]
    The features extract_stereo returns, and the call's times: total_ms always; left_ms and
    right_ms on the reference and portable backends, None on cuda; stereo_matching_ms None
    (nothing is matched).

Raises
------
ValueError
    An image that is not a 2-D uint8 array, or images of unequal size.
RuntimeError
    A CUDA failure (backend "cuda").)";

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
  m.def("cuda_available", &cuda_available,
        "Whether backend=\"cuda\" can work here.\n\nReturns\n-------\nbool\n"
        "    True when a CUDA device is usable; always False in builds without CUDA.");

  nb::class_<PyStereoFeatures>(m, "StereoFeatures",
                               "Both images of a pair, as Extractor.extract_stereo returns them.")
      .def_ro("left", &PyStereoFeatures::left, "The left image's (keypoints, descriptors).")
      .def_ro("right", &PyStereoFeatures::right, "The right image's (keypoints, descriptors).")
      .def_ro("left_mono_count", &PyStereoFeatures::left_mono_count, "The left extraction's mono count.")
      .def_ro("right_mono_count", &PyStereoFeatures::right_mono_count, "The right extraction's mono count.")
      .def_ro("u_right", &PyStereoFeatures::u_right,
              "float32, one per left keypoint: the matched right x (-1 when unmatched); empty "
              "without a calibration.")
      .def_ro("depth", &PyStereoFeatures::depth,
              "float32, one per left keypoint: the depth in metres (-1 when unmatched); empty "
              "without a calibration.");

  nb::class_<PyExtractor> extractor(m, "Extractor", kExtractorDoc);
  extractor
      .def("__init__", [](PyExtractor* self, const nb::int_& nfeatures, double scale_factor,
                          const nb::int_& nlevels, const nb::int_& ini_fast, const nb::int_& min_fast,
                          const std::string& backend, const std::string& rounding) {
             ExtractorConfig config;
             config.nfeatures = int_setting(nfeatures, "nfeatures");
             config.scale_factor = static_cast<float>(scale_factor);
             config.nlevels = int_setting(nlevels, "nlevels");
             config.ini_th_fast = int_setting(ini_fast, "ini_fast");
             config.min_th_fast = int_setting(min_fast, "min_fast");
             config.rounding = parse_rounding(rounding);
             config.validate();  // ValueError before a backend starts
             new (self) PyExtractor(config, available_backend(backend));
           },
           "nfeatures"_a = 1200, "scale_factor"_a = 1.2, "nlevels"_a = 8, "ini_fast"_a = 20,
           "min_fast"_a = 7, "backend"_a = "reference", "rounding"_a = "separate")
      .def("extract",
           [](PyExtractor& self, const AnyArray& image, const Lapping& lapping) {
             const cv::Mat gray = image_from_array(image, "image");
             const Features f = self.run([&](Extractor& e) { return e.extract(gray, lapping_area(lapping)); });
             self.set_mono_count(f.mono_count);
             return features_to_tuple(f);
           },
           "image"_a, "lapping"_a = nb::none(), kExtractDoc)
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
           "left"_a, "right"_a, "left_lapping"_a = nb::none(), "right_lapping"_a = nb::none(),
           kExtractStereoDoc)
      .def("extract_stereo_timed",
           [](PyExtractor& self, const AnyArray& left, const AnyArray& right,
              const Lapping& left_lapping, const Lapping& right_lapping) {
             const cv::Mat l = image_from_array(left, "left image");
             const cv::Mat r = image_from_array(right, "right image");
             ExtractionTimes times;
             const StereoFeatures s = self.run([&](Extractor& e) {
               return e.extract_stereo(l, r, lapping_area(left_lapping), lapping_area(right_lapping), times);
             });
             self.set_mono_count(s.left.mono_count);
             return std::make_pair(to_python(s), times);
           },
           "left"_a, "right"_a, "left_lapping"_a = nb::none(), "right_lapping"_a = nb::none(),
           kExtractStereoTimedDoc)
      .def("pyramid", [](PyExtractor& self) { return pyramid_arrays(self); },
           "The last extracted image's pyramid, as ORB-SLAM3's mvImagePyramid.\n\n"
           "Returns\n-------\nlist[numpy.ndarray]\n    One 2-D uint8 array (a copy) per level, level 0 first;\n"
           "    empty before the first extraction.")
      .def("scale_tables", [](const PyExtractor& e) { return scale_tables_dict(e.extractor().scales()); },
           "The scale tables of this extractor's settings.\n\n"
           "Returns\n-------\ndict[str, numpy.ndarray]\n    scale_factors, inv_scale_factors, sigma2, inv_sigma2 (float32),\n"
           "    features_per_level and patch_sizes (int32), one entry per level.")
      .def_prop_ro("mono_count", &PyExtractor::mono_count,
                   "How many keypoints of the last extraction lie outside the lapping area (they come "
                   "first): ORB-SLAM3's return value. 0 before the first extraction.")
      .def_prop_ro("backend", [](const PyExtractor& e) { return to_string(e.extractor().backend()); },
                   "The backend's name: \"reference\", \"portable\" or \"cuda\".")
      .def_prop_ro("nfeatures", [](const PyExtractor& e) { return e.extractor().config().nfeatures; },
                   "ORBextractor.nFeatures.")
      .def_prop_ro("scale_factor", [](const PyExtractor& e) { return float_value(e.extractor().config().scale_factor); },
                   "ORBextractor.scaleFactor, as typed (the extractor uses its float32 value).")
      .def_prop_ro("nlevels", [](const PyExtractor& e) { return e.extractor().config().nlevels; },
                   "ORBextractor.nLevels.")
      .def_prop_ro("ini_fast", [](const PyExtractor& e) { return e.extractor().config().ini_th_fast; },
                   "ORBextractor.iniThFAST.")
      .def_prop_ro("min_fast", [](const PyExtractor& e) { return e.extractor().config().min_th_fast; },
                   "ORBextractor.minThFAST.")
      .def_prop_ro("rounding", [](const PyExtractor& e) { return rounding_name(e.extractor().config().rounding); },
                   "\"separate\" or \"fused\" (see the class documentation).")
      .def("__repr__", [](const PyExtractor& e) {
        const ExtractorConfig& c = e.extractor().config();
        return "orbgpu.Extractor(nfeatures=" + std::to_string(c.nfeatures) +
               ", scale_factor=" + float_text(c.scale_factor) + ", nlevels=" +
               std::to_string(c.nlevels) + ", ini_fast=" + std::to_string(c.ini_th_fast) +
               ", min_fast=" + std::to_string(c.min_th_fast) + ", backend='" +
               to_string(e.extractor().backend()) + "', rounding='" + rounding_name(c.rounding) + "')";
      });
  bind_stereo_matching(m, extractor);
}

}  // namespace orbgpu::python
