#pragma once
// The parts of the orbgpu._orbgpu module, one per binding file.
#include <nanobind/nanobind.h>

namespace orbgpu::python {

void bind_settings(nanobind::module_& m);   // ExtractorConfig, parse_settings, scale tables
void bind_extraction_times(nanobind::module_& m);  // ExtractionTimes (the timed extract_stereo)
void bind_extractor(nanobind::module_& m);  // Extractor, StereoFeatures, cuda_available
void bind_agreement(nanobind::module_& m);  // compare_features and its figures
void bind_dump(nanobind::module_& m);       // the golden dump format
void bind_io(nanobind::module_& m);         // load_gray_image

}  // namespace orbgpu::python
