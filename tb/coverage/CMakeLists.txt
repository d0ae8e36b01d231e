# The testbench's functional coverage: covergroups (one file each), the model of one process, the
# UCIS XML writer and --coverage (docs/coverage.md). Header-only use of tb/sim's types.
add_library(normgen_coverage STATIC configuration.cpp covergroup.cpp handshake.cpp line.cpp misuse.cpp model.cpp
  output.cpp timing.cpp tlm.cpp tlm_monitor.cpp ucis_xml.cpp)
target_include_directories(normgen_coverage PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_coverage PUBLIC normgen_pin normgen_tlm)
