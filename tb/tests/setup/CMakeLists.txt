add_executable(setup_tests setup_unit_test.cpp setup_price_test.cpp)
target_include_directories(setup_tests PRIVATE ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(setup_tests PRIVATE normgen_explore GTest::gtest_main)
gtest_discover_tests(setup_tests NO_PRETTY_VALUES TEST_FILTER "SetupUnit.*:SetupPrice.*" PROPERTIES LABELS "unit")
gtest_discover_tests(setup_tests NO_PRETTY_VALUES TEST_FILTER "SetupUnitRegression.*" PROPERTIES LABELS "regression")

# The generated Verilog under Icarus, against the C++ unit.
if(NORMGEN_RTL)
  add_executable(setup_rtl_tests setup_rtl_test.cpp)
  target_link_libraries(setup_rtl_tests PRIVATE normgen_setup_rtl normgen_explore GTest::gtest_main)
  target_compile_definitions(setup_rtl_tests PRIVATE NORMGEN_IVERILOG="${IVERILOG_EXECUTABLE}" NORMGEN_VVP="${VVP_EXECUTABLE}")
  gtest_discover_tests(setup_rtl_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")
endif()

# The options of run, ref and sweep, through the binary.
add_executable(setup_cli_tests setup_cli_test.cpp ${PROJECT_SOURCE_DIR}/tb/tests/cli/run_binary.cpp)
target_include_directories(setup_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(setup_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(setup_cli_tests PRIVATE NORMGEN_BINARY="$<TARGET_FILE:normgen>")
add_dependencies(setup_cli_tests normgen)
gtest_discover_tests(setup_cli_tests NO_PRETTY_VALUES PROPERTIES LABELS "integration")

# Yosys against the cost formula (slow: minutes per configuration).
if(NORMGEN_RTL)
  add_executable(setup_synth_tests setup_synth_test.cpp)
  target_link_libraries(setup_synth_tests PRIVATE normgen_setup_rtl normgen_explore GTest::gtest_main)
  target_compile_definitions(setup_synth_tests PRIVATE NORMGEN_PYTHON="${PROJECT_SOURCE_DIR}/.venv/bin/python"
                             NORMGEN_SYNTH_SETUP="${PROJECT_SOURCE_DIR}/tools/synth_setup.py")
  gtest_discover_tests(setup_synth_tests NO_PRETTY_VALUES PROPERTIES LABELS "regression" TIMEOUT 3600)
endif()
