add_executable(tlm_tests block_test.cpp control_test.cpp equivalence_test.cpp fuzz_test.cpp fuzzer.cpp pin_timing_test.cpp probe.cpp protocol_test.cpp
                         line_setup_writes_test.cpp result_fifo_test.cpp sticky_status_test.cpp)
target_link_libraries(tlm_tests PRIVATE normgen_tlm_tb normgen_test_support normgen_sc_gtest_main)
gtest_discover_tests(tlm_tests NO_PRETTY_VALUES TEST_FILTER "-Regression*" PROPERTIES LABELS "integration")
gtest_discover_tests(tlm_tests NO_PRETTY_VALUES TEST_FILTER "Regression*" PROPERTIES LABELS "regression")

add_test(NAME tlm_example_initiator COMMAND tlm_example_initiator)
set_tests_properties(tlm_example_initiator PROPERTIES LABELS "integration")

# The command line: compare exits 0 on the default configuration, 2 where the TLM model declines.
add_test(NAME normgen_compare_identical COMMAND normgen compare --lines 100 --seed 7 --clock-ns 41.7)
add_test(NAME normgen_compare_refuses_literal_control_unit COMMAND normgen compare --variant patent)
set_tests_properties(normgen_compare_identical PROPERTIES LABELS "integration")
set_tests_properties(normgen_compare_refuses_literal_control_unit PROPERTIES LABELS "integration" WILL_FAIL TRUE)
add_test(NAME normgen_run_model_tlm COMMAND normgen run --model tlm --pixels 200 --repeat 3 --reset-after 4 --rows 0)
set_tests_properties(normgen_run_model_tlm PROPERTIES LABELS "integration")
