# The normgen binary as a user runs it.
add_executable(cli_tests bad_input_test.cpp conventions_test.cpp help_constants_test.cpp line_file_test.cpp long_delay_test.cpp misuse_cli_test.cpp output_files_test.cpp overflow_report_test.cpp quiet_and_files_test.cpp
  reliability_test.cpp run_binary.cpp run_command_test.cpp standard_output_test.cpp verdict_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main normgen_explore)  # normgen_explore: the constants help_constants_test checks
target_compile_definitions(cli_tests PRIVATE NORMGEN_BINARY="$<TARGET_FILE:normgen>" NORMGEN_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_tests normgen)
gtest_discover_tests(cli_tests NO_PRETTY_VALUES PROPERTIES LABELS "integration")

# The option declarations and cli::Command, in process.
add_executable(option_tests option_test.cpp)
target_link_libraries(option_tests PRIVATE normgen_app normgen_sc_gtest_main GTest::gtest)
gtest_discover_tests(option_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")

# A model's FieldError told as the option that fills its field, on the errors of the layers below tb/app.
add_executable(error_line_tests error_line_test.cpp)
target_link_libraries(error_line_tests PRIVATE normgen_app normgen_sc_gtest_main GTest::gtest)
gtest_discover_tests(error_line_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")

# tools/plot_line.py, the quick start's plot, on CSVs of `run` and `ref`.
add_test(NAME plot_line_tool
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_line_test.sh $<TARGET_FILE:normgen> ${PROJECT_SOURCE_DIR}/.venv/bin/python
          ${PROJECT_SOURCE_DIR}/tools ${CMAKE_CURRENT_BINARY_DIR}/plot_line)
set_tests_properties(plot_line_tool PROPERTIES LABELS "integration")
