// ORB-SLAM3 settings files and the scale tables (orbgpu/extractor_config.hpp, scale_tables.hpp).
#include <string>

#include <nanobind/stl/string.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "orbgpu/extractor_config.hpp"
#include "orbgpu/scale_tables.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace orbgpu::python {

void bind_settings(nb::module_& m) {
  m.def("_load_settings", [](const std::string& path) {
          const ExtractorConfig c = load_orbslam3_settings(path);
          nb::dict d;
          d["nfeatures"] = c.nfeatures;
          d["scale_factor"] = c.scale_factor;
          d["nlevels"] = c.nlevels;
          d["ini_fast"] = c.ini_th_fast;
          d["min_fast"] = c.min_th_fast;
          return d;
        }, "path"_a,
        "The ORBextractor.* keys of an ORB-SLAM3 settings file as Extractor keyword arguments.");

  m.def("scale_tables", [](int nfeatures, float scale_factor, int nlevels) {
          ExtractorConfig c;
          c.nfeatures = nfeatures;
          c.scale_factor = scale_factor;
          c.nlevels = nlevels;
          c.validate();
          return scale_tables_dict(ScaleTables::compute(c));
        }, "nfeatures"_a = 1200, "scale_factor"_a = 1.2f, "nlevels"_a = 8,
        "ORB-SLAM3's scale tables and per-level feature budgets, as a dict of NumPy arrays.");
}

}  // namespace orbgpu::python
