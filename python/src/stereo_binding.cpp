// Rectified-stereo matching (orbgpu/stereo.hpp, stereo_dump.hpp): StereoCalibration and its
// settings files, the calibrated Extractor.extract_stereo and extract_stereo_timed,
// Extractor.stereo_pyramid, the bare match_stereo and the stereo dump format.
#include <filesystem>
#include <string>
#include <vector>

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "orbgpu/extraction_times.hpp"
#include "orbgpu/stereo.hpp"
#include "orbgpu/stereo_dump.hpp"
#include "py_extractor.hpp"
#include "py_values.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace orbgpu::python {
namespace {

StereoMatcher parse_matcher(const std::string& name) {
  if (name == "portable") return StereoMatcher::Portable;
  if (name == "reference") return StereoMatcher::Reference;
  throw std::invalid_argument("orbgpu: matcher must be 'portable' or 'reference', got '" + name + "'");
}

using Size = std::pair<int, int>;  // (width, height)

nb::dict stereo_dump_dict(const StereoDump& d) {
  nb::dict out;
  out["left_count"] = d.left_count;
  out["right_count"] = d.right_count;
  out["matched"] = d.matched;
  out["image_size"] = nb::make_tuple(d.image_size.width, d.image_size.height);
  out["calibration"] = d.calibration;
  out["u_right"] = floats_to_array(d.matches.u_right);
  out["depth"] = floats_to_array(d.matches.depth);
  return out;
}

// A calibrated pair: both sides and the matches.
PyStereoFeatures matched_to_python(const StereoFeatures& s) {
  PyStereoFeatures out = to_python(s);
  out.u_right = floats_to_array(s.matches.u_right);
  out.depth = floats_to_array(s.matches.depth);
  return out;
}

std::vector<cv::Mat> levels_from_list(const nb::handle& levels, const char* what) {
  std::vector<cv::Mat> out;
  for (nb::handle level : levels) out.push_back(image_from_array(nb::cast<AnyArray>(level), what));
  return out;
}

}  // namespace

void bind_stereo_matching(nb::module_& m, nb::class_<PyExtractor>& extractor) {
  nb::class_<StereoCalibration>(m, "StereoCalibration",
                                R"(A rectified pair's calibration, ORB-SLAM3's Camera.fx and Camera.bf.

Parameters
----------
fx : float
    Focal length of the rectified left camera in pixels (finite, positive; used as float32).
bf : float
    Baseline in metres times fx (finite, positive; used as float32).

Raises
------
ValueError
    fx or bf not finite and positive.)")
      .def("__init__", [](StereoCalibration* c, double fx, double bf) {
             new (c) StereoCalibration{static_cast<float>(fx), static_cast<float>(bf)};
             c->validate();
           }, "fx"_a, "bf"_a)
      .def_prop_ro("fx", [](const StereoCalibration& c) { return float_value(c.fx); },
                   "Camera.fx, as typed (matching uses its float32 value).")
      .def_prop_ro("bf", [](const StereoCalibration& c) { return float_value(c.bf); },
                   "Camera.bf, as typed (matching uses its float32 value).")
      .def("__repr__", [](const StereoCalibration& c) {
        return "orbgpu.StereoCalibration(fx=" + float_text(c.fx) + ", bf=" + float_text(c.bf) + ")";
      });

  extractor
      .def("extract_stereo",
           [](PyExtractor& self, const AnyArray& left, const AnyArray& right,
              const StereoCalibration& calibration) {
             const cv::Mat l = image_from_array(left, "left image");
             const cv::Mat r = image_from_array(right, "right image");
             const StereoFeatures s =
                 self.run([&](Extractor& e) { return e.extract_stereo(l, r, calibration); });
             self.set_mono_count(s.left.mono_count);
             return matched_to_python(s);
           },
           "left"_a, "right"_a, "calibration"_a,
           R"(A rectified pinhole pair as ORB-SLAM3's stereo Frame processes it: both images
extracted with lapping (0, 0), then Frame::ComputeStereoMatches.

Parameters
----------
left, right : numpy.ndarray
    2-D uint8 arrays of equal size.
calibration : StereoCalibration
    The pair's fx and bf.

Returns
-------
StereoFeatures
    left and right as (keypoints, descriptors), and u_right and depth: float32, one per left
    keypoint, -1 where unmatched.

Raises
------
ValueError
    An image that is not a 2-D uint8 array, or images of unequal size.
RuntimeError
    A CUDA failure (backend "cuda").)")
      .def("extract_stereo_timed",
           [](PyExtractor& self, const AnyArray& left, const AnyArray& right,
              const StereoCalibration& calibration) {
             const cv::Mat l = image_from_array(left, "left image");
             const cv::Mat r = image_from_array(right, "right image");
             ExtractionTimes times;
             const StereoFeatures s =
                 self.run([&](Extractor& e) { return e.extract_stereo(l, r, calibration, times); });
             self.set_mono_count(s.left.mono_count);
             return std::make_pair(matched_to_python(s), times);
           },
           "left"_a, "right"_a, "calibration"_a,
           R"(extract_stereo(left, right, calibration), timed: the same features and matches, and
where the call's time went.

Parameters
----------
left, right : numpy.ndarray
    2-D uint8 arrays of equal size.
calibration : StereoCalibration
    The pair's fx and bf.

Returns
-------
tuple[StereoFeatures, ExtractionTimes]
    The StereoFeatures extract_stereo returns, and the call's times: total_ms always; left_ms,
    right_ms and stereo_matching_ms on the reference and portable backends (their sum is at
    most total_ms), None on cuda (one device submission, not timed apart).

Raises
------
ValueError
    An image that is not a 2-D uint8 array, or images of unequal size.
RuntimeError
    A CUDA failure (backend "cuda").)")
      .def("stereo_pyramid",
           [](PyExtractor& self, int image) {
             return levels_to_list(self.run([image](Extractor& e) { return deep_copies(e.stereo_pyramid(image)); }));
           },
           "image"_a,
           "The pyramid of one image of the last stereo extraction.\n\nParameters\n----------\n"
           "image : int\n    0 (left) or 1 (right).\n\nReturns\n-------\nlist[numpy.ndarray]\n"
           "    One 2-D uint8 array (a copy) per level.\n\nRaises\n------\nValueError\n"
           "    image is neither 0 nor 1.");

  m.def("match_stereo",
        [](const nb::handle& left_keypoints, const nb::handle& left_descriptors,
           const nb::handle& right_keypoints, const nb::handle& right_descriptors,
           const nb::handle& left_pyramid, const nb::handle& right_pyramid,
           const StereoCalibration& calibration, const nb::int_& nfeatures, double scale_factor,
           const nb::int_& nlevels, const std::string& matcher) {
          const Features l = features_from_arrays(left_keypoints, left_descriptors, -1);
          const Features r = features_from_arrays(right_keypoints, right_descriptors, -1);
          const std::vector<cv::Mat> lp = levels_from_list(left_pyramid, "left pyramid level");
          const std::vector<cv::Mat> rp = levels_from_list(right_pyramid, "right pyramid level");
          ExtractorConfig config;
          config.nfeatures = int_setting(nfeatures, "nfeatures");
          config.scale_factor = static_cast<float>(scale_factor);
          config.nlevels = int_setting(nlevels, "nlevels");
          config.validate();
          const ScaleTables scales = ScaleTables::compute(config);
          const StereoMatcher which = parse_matcher(matcher);
          StereoMatches matches;
          {
            nb::gil_scoped_release released;
            matches = match_stereo(l, r, lp, rp, scales, calibration, which);
          }
          return nb::make_tuple(floats_to_array(matches.u_right), floats_to_array(matches.depth));
        },
        "left_keypoints"_a, "left_descriptors"_a, "right_keypoints"_a, "right_descriptors"_a,
        "left_pyramid"_a, "right_pyramid"_a, "calibration"_a, "nfeatures"_a = 1200,
        "scale_factor"_a = 1.2, "nlevels"_a = 8, "matcher"_a = "portable",
        R"(ORB-SLAM3's stereo matching (Frame::ComputeStereoMatches) of two extractions you have.

Parameters
----------
left_keypoints, left_descriptors, right_keypoints, right_descriptors : numpy.ndarray
    Both images' Extractor.extract results, made with lapping (0, 0).
left_pyramid, right_pyramid : list[numpy.ndarray]
    Both images' Extractor.pyramid() (2-D uint8 arrays, level 0 first).
calibration : StereoCalibration
    The pair's fx and bf.
nfeatures, scale_factor, nlevels
    The extractions' settings (they give the scale tables).
matcher : str
    "portable" (orbgpu's arithmetic, as the Cuda backend) or "reference" (OpenCV's).

Returns
-------
tuple[numpy.ndarray, numpy.ndarray]
    (u_right, depth): float32, one per left keypoint, -1 where unmatched.

Raises
------
ValueError
    Arrays of the wrong dtype, shape or length, pyramids that do not fit the settings, bad
    settings or an unknown matcher.)");

  m.def("_load_stereo_settings", &load_orbslam3_stereo_calibration, "path"_a);
  m.def("format_stereo_dump", [](const PyStereoFeatures& pair, const Size& image_size,
                                 const StereoCalibration& calibration) {
          return format_stereo_dump(pair.native, cv::Size(image_size.first, image_size.second),
                                    calibration);
        }, "pair"_a, "image_size"_a, "calibration"_a,
        R"(The stereo-match dump of a calibrated extract_stereo result, byte for byte what
orbgpu-extract --stereo --dump writes.

Parameters
----------
pair : StereoFeatures
    A calibrated Extractor.extract_stereo result.
image_size : tuple[int, int]
    (width, height) of the images.
calibration : StereoCalibration
    The calibration the pair was matched with.

Returns
-------
str
    The header line and one line per left keypoint.)");
  m.def("write_stereo_dump", [](const std::filesystem::path& path, const PyStereoFeatures& pair,
                                const Size& image_size, const StereoCalibration& calibration) {
          write_stereo_dump(path.string(), pair.native, cv::Size(image_size.first, image_size.second),
                            calibration);
        }, "path"_a, "pair"_a, "image_size"_a, "calibration"_a,
        R"(Writes format_stereo_dump(pair, image_size, calibration) to a file.

Parameters
----------
path : str or os.PathLike
    The dump file (replaced if it exists).
pair : StereoFeatures
    A calibrated Extractor.extract_stereo result.
image_size : tuple[int, int]
    (width, height) of the images.
calibration : StereoCalibration
    The calibration the pair was matched with.

Raises
------
RuntimeError
    The file cannot be written.)");
  m.def("read_stereo_dump",
        [](const std::filesystem::path& path) { return stereo_dump_dict(read_stereo_dump(path.string())); },
        "path"_a,
        R"(Reads a stereo-match dump (orbgpu-extract --stereo --dump, write_stereo_dump).

Parameters
----------
path : str or os.PathLike
    The dump file.

Returns
-------
dict
    left_count, right_count, matched (int), image_size ((width, height)), calibration
    (StereoCalibration), u_right and depth (float32 arrays).

Raises
------
RuntimeError
    The file is missing, unreadable or not a stereo dump.)");
}

}  // namespace orbgpu::python
