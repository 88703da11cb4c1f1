// orbgpu.ExtractionTimes (orbgpu/extraction_times.hpp): where one timed
// Extractor.extract_stereo_timed call's time went.
#include <optional>
#include <string>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include "bindings.hpp"
#include "orbgpu/extraction_times.hpp"

namespace nb = nanobind;

namespace orbgpu::python {
namespace {

std::string ms_text(const std::optional<double>& ms) { return ms ? std::to_string(*ms) : "None"; }

}  // namespace

void bind_extraction_times(nb::module_& m) {
  nb::class_<ExtractionTimes>(m, "ExtractionTimes",
                              R"(Where the time of one Extractor.extract_stereo_timed call went, in
milliseconds of the host's steady clock.

The reference and portable backends run the stages one after another on the host and time each
(stereo_matching_ms only for a call with a StereoCalibration); the cuda backend extracts both
images and matches them in one device submission, so it sets total_ms only and the parts are
None. Where the parts are set, left_ms + right_ms (+ stereo_matching_ms) <= total_ms.)")
      .def_prop_ro("total_ms", [](const ExtractionTimes& t) { return t.total_ms; },
                   "The whole call: input checks, both extractions, matching, copies.")
      .def_prop_ro("left_ms", [](const ExtractionTimes& t) { return t.left_ms; },
                   "The left image's extraction, or None where the backend does not time it apart.")
      .def_prop_ro("right_ms", [](const ExtractionTimes& t) { return t.right_ms; },
                   "The right image's extraction (it runs first), or None where the backend does not "
                   "time it apart.")
      .def_prop_ro("stereo_matching_ms", [](const ExtractionTimes& t) { return t.stereo_matching_ms; },
                   "Stereo matching, or None: a call without a calibration, or the cuda backend.")
      .def("__repr__", [](const ExtractionTimes& t) {
        return "orbgpu.ExtractionTimes(total_ms=" + std::to_string(t.total_ms) + ", left_ms=" +
               ms_text(t.left_ms) + ", right_ms=" + ms_text(t.right_ms) +
               ", stereo_matching_ms=" + ms_text(t.stereo_matching_ms) + ")";
      });
}

}  // namespace orbgpu::python
