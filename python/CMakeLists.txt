# The Python extension module orbgpu._orbgpu (nanobind), built by `pip install .` through
# scikit-build-core (pyproject.toml at the repository root sets ORBGPU_BUILD_PYTHON=ON).
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_VARIABLE nanobind_DIR OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE nanobind_query)
  if(NOT nanobind_query EQUAL 0)
    message(FATAL_ERROR "orbgpu: the Python bindings need nanobind for ${Python_EXECUTABLE} "
                        "(pip install nanobind, or build through pip install .)")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_orbgpu NB_STATIC
  src/module.cpp
  src/arrays.cpp
  src/agreement_binding.cpp
  src/dump_binding.cpp
  src/extractor_binding.cpp
  src/io_binding.cpp
  src/py_values.cpp
  src/settings_binding.cpp
  src/stereo_binding.cpp
  src/times_binding.cpp)
target_link_libraries(_orbgpu PRIVATE orbgpu orbgpu_agree orbgpu_io)
target_compile_options(_orbgpu PRIVATE -Wall -Wextra)
install(TARGETS _orbgpu LIBRARY DESTINATION orbgpu COMPONENT python)
