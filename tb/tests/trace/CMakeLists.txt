# The VCD writer against SystemC's own tracer, in one simulation each.
add_executable(trace_tests vcd_writer_test.cpp)
target_link_libraries(trace_tests PRIVATE normgen_trace normgen_tb normgen_test_support normgen_sc_gtest_main)
# testing::TempDir() in the build tree, not /tmp: the suite leaves /tmp as it found it.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(trace_tests NO_PRETTY_VALUES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS "unit"
  ENVIRONMENT TEST_TMPDIR=${CMAKE_CURRENT_BINARY_DIR}/tmp/)
