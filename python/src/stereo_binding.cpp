// Rectified-stereo matching (orbgpu/stereo.hpp, stereo_dump.hpp): StereoCalibration and its
// settings files, the calibrated Extractor.extract_stereo, Extractor.stereo_pyramid, the bare
// match_stereo and the stereo dump format.
#include <string>
#include <vector>

#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "orbgpu/stereo.hpp"
#include "orbgpu/stereo_dump.hpp"
#include "py_extractor.hpp"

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

std::vector<cv::Mat> levels_from_list(const nb::handle& levels, const char* what) {
  std::vector<cv::Mat> out;
  for (nb::handle level : levels) out.push_back(image_from_array(nb::cast<AnyArray>(level), what));
  return out;
}

}  // namespace

void bind_stereo_matching(nb::module_& m, nb::class_<PyExtractor>& extractor) {
  nb::class_<StereoCalibration>(m, "StereoCalibration",
                                "A rectified pair's fx (pixels) and bf (baseline in metres times fx), "
                                "ORB-SLAM3's Camera.fx and Camera.bf.")
      .def("__init__", [](StereoCalibration* c, float fx, float bf) {
             new (c) StereoCalibration{fx, bf};
             c->validate();
           }, "fx"_a, "bf"_a)
      .def_ro("fx", &StereoCalibration::fx)
      .def_ro("bf", &StereoCalibration::bf)
      .def("__repr__", [](const StereoCalibration& c) {
        return "orbgpu.StereoCalibration(fx=" + std::to_string(c.fx) + ", bf=" + std::to_string(c.bf) + ")";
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
             PyStereoFeatures out = to_python(s);
             out.u_right = floats_to_array(s.matches.u_right);
             out.depth = floats_to_array(s.matches.depth);
             return out;
           },
           "left"_a, "right"_a, "calibration"_a,
           "A rectified pinhole pair as ORB-SLAM3's stereo Frame processes it (both images with "
           "lapping (0, 0)), then stereo matching: u_right and depth, -1 where unmatched.")
      .def("stereo_pyramid",
           [](PyExtractor& self, int image) {
             return levels_to_list(self.run([image](Extractor& e) { return deep_copies(e.stereo_pyramid(image)); }));
           },
           "image"_a, "The pyramid of image 0 (left) or 1 (right) of the last stereo extraction.");

  m.def("match_stereo",
        [](const nb::handle& left_keypoints, const nb::handle& left_descriptors,
           const nb::handle& right_keypoints, const nb::handle& right_descriptors,
           const nb::handle& left_pyramid, const nb::handle& right_pyramid,
           const StereoCalibration& calibration, int nfeatures, float scale_factor, int nlevels,
           const std::string& matcher) {
          const Features l = features_from_arrays(left_keypoints, left_descriptors, -1);
          const Features r = features_from_arrays(right_keypoints, right_descriptors, -1);
          const std::vector<cv::Mat> lp = levels_from_list(left_pyramid, "left pyramid level");
          const std::vector<cv::Mat> rp = levels_from_list(right_pyramid, "right pyramid level");
          ExtractorConfig config;
          config.nfeatures = nfeatures;
          config.scale_factor = scale_factor;
          config.nlevels = nlevels;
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
        "scale_factor"_a = 1.2f, "nlevels"_a = 8, "matcher"_a = "portable",
        "ORB-SLAM3's stereo matching of two extractions made with lapping (0, 0) and their "
        "pyramids (Extractor.pyramid() of each image; the scale settings must be the "
        "extractions'): (u_right, depth), float32, -1 where unmatched.");

  m.def("_load_stereo_settings", &load_orbslam3_stereo_calibration, "path"_a);
  m.def("format_stereo_dump", [](const PyStereoFeatures& pair, const Size& image_size,
                                 const StereoCalibration& calibration) {
          return format_stereo_dump(pair.native, cv::Size(image_size.first, image_size.second),
                                    calibration);
        }, "pair"_a, "image_size"_a, "calibration"_a,
        "The stereo-match dump of a calibrated extract_stereo result (image_size = (width, "
        "height)), byte for byte what orbgpu-extract --stereo --dump writes.");
  m.def("write_stereo_dump", [](const std::string& path, const PyStereoFeatures& pair,
                                const Size& image_size, const StereoCalibration& calibration) {
          write_stereo_dump(path, pair.native, cv::Size(image_size.first, image_size.second),
                            calibration);
        }, "path"_a, "pair"_a, "image_size"_a, "calibration"_a);
  m.def("read_stereo_dump", [](const std::string& path) { return stereo_dump_dict(read_stereo_dump(path)); },
        "path"_a,
        "Reads a stereo-match dump: a dict of left_count, right_count, matched, image_size, "
        "calibration, u_right and depth.");
}

}  // namespace orbgpu::python
