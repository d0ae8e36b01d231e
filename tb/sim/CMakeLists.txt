# Pin-level testbench: clock, Fig. 5 driver, monitor, scoreboard, handshake and protocol checkers.
add_library(normgen_tb STATIC
  clock_source.cpp
  edge_checks.cpp
  error_log.cpp
  handshake_checker.cpp
  line_driver.cpp
  netlist_dump.cpp
  op10_capture.cpp
  pin_sequence.cpp
  protocol_checker.cpp
  scoreboard.cpp
  strobe_monitor.cpp
  testbench.cpp
  timing_checker.cpp
  timing_paths.cpp)
target_include_directories(normgen_tb PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_tb PUBLIC normgen_pin normgen_rtl normgen_trace normgen_coverage)
