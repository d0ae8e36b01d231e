# Reference arithmetic: plain C++, no SystemC. Everything else is checked against it.
add_library(normgen_ref STATIC
  device_config.cpp
  fixed_point.cpp
  cordic.cpp
  line_record.cpp
  line_setup.cpp
  reference_line.cpp
  setup_unit.cpp
  setup_unit_bound.cpp
  variant.cpp
  vec3.cpp)
target_include_directories(normgen_ref PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(normgen_ref PUBLIC quadmath)
target_compile_features(normgen_ref PUBLIC cxx_std_17)
