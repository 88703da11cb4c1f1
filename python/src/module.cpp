// orbgpu._orbgpu: the C++ library's Python interface (the orbgpu package re-exports it).
#include "arrays.hpp"
#include "bindings.hpp"

NB_MODULE(_orbgpu, m) {
  m.doc() = "ORB-SLAM3's ORB feature extraction, bit for bit (orbgpu)";
  m.attr("KEYPOINT_DTYPE") = orbgpu::python::keypoint_dtype();
  orbgpu::python::bind_settings(m);
  orbgpu::python::bind_extraction_times(m);
  orbgpu::python::bind_extractor(m);
  orbgpu::python::bind_agreement(m);
  orbgpu::python::bind_dump(m);
  orbgpu::python::bind_io(m);
}
