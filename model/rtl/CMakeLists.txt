# Verilog of the pin-level device, read from its elaborated SystemC hierarchy (docs/rtl.md).
# The Verilated device (--model rtl): Verilated and compiled at run time for the run's
# configuration, loaded with dlopen (verilated_library.hpp).
add_library(normgen_rtl STATIC device_harness.cpp leaf_block.cpp verilated_device.cpp verilated_library.cpp
  verilog_blocks.cpp verilog_netlist.cpp)
target_include_directories(normgen_rtl PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(normgen_rtl PUBLIC normgen_pin normgen_system ${CMAKE_DL_LIBS})  # system: child processes, scratch cleanup
# The external set-up unit's Verilog (docs/setup-unit.md): plain C++ on normgen_ref.
add_library(normgen_setup_rtl STATIC setup_unit_verilog.cpp)
target_include_directories(normgen_setup_rtl PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(normgen_setup_rtl PUBLIC normgen_ref)

# The RTL tests, the Verilated model and synthesis need these; a missing one stops the configure
# rather than leaving those parts silently out (tools/setup.sh installs them).
option(NORMGEN_RTL "RTL tests, --model rtl and synthesis (verilator, iverilog, yosys)" ON)
if(NORMGEN_RTL)
  foreach(tool verilator iverilog vvp yosys)
    string(TOUPPER ${tool} var)
    find_program(${var}_EXECUTABLE ${tool})
    if(NOT ${var}_EXECUTABLE)
      message(FATAL_ERROR "${tool} not found: run tools/setup.sh (apt-get install verilator iverilog yosys), "
                          "or configure with -DNORMGEN_RTL=OFF to build without the RTL parts")
    endif()
  endforeach()
endif()
# The look-ahead forms' pipelined datapath (docs/exploration.md, "Look-ahead forms"): plain C++.
add_library(normgen_lookahead_rtl STATIC lookahead_verilog.cpp)
target_include_directories(normgen_lookahead_rtl PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(normgen_lookahead_rtl PUBLIC normgen_explore)
