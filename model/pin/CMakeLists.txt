# Pin-level cycle model: one SC_MODULE per patent block (Fig. 1-4).
add_library(normgen_pin STATIC
  adder.cpp
  and_gate.cpp
  control_unit.cpp
  d_flip_flop.cpp
  data_register.cpp
  device.cpp
  device_trace.cpp
  down_counter.cpp
  inverter.cpp
  multiplexer.cpp
  multiplier.cpp
  pin_bundle.cpp
  shift_wiring.cpp
  slice.cpp
  two_input_register.cpp)
target_include_directories(normgen_pin PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(normgen_pin PUBLIC normgen_ref normgen::systemc)
