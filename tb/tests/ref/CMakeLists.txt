add_executable(ref_tests arithmetic_test.cpp line_setup_test.cpp recurrence_bound_test.cpp narrow_step_test.cpp
                         code_step_test.cpp datapath_golden_test.cpp)
target_link_libraries(ref_tests PRIVATE normgen_ref GTest::gtest_main)
target_include_directories(ref_tests PRIVATE ${PROJECT_SOURCE_DIR}/tb)
gtest_discover_tests(ref_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")
