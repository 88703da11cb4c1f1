// Image loading as the tools do it (orbgpu/io/euroc.hpp).
#include <string>

#include <nanobind/stl/string.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "orbgpu/io/euroc.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace orbgpu::python {

void bind_io(nb::module_& m) {
  m.def("load_gray_image", [](const std::string& path) { return image_to_array(io::load_gray_image(path)); },
        "path"_a,
        "Decodes an image file as a 2-D uint8 array exactly as orbgpu-extract does (binary PGM "
        "always; PNG, JPEG and the other OpenCV formats in builds with image codecs; color "
        "images converted by OpenCV). Raises RuntimeError naming the file when it cannot.");
}

}  // namespace orbgpu::python
