add_executable(pin_tests handshake_test.cpp netlist_test.cpp open_points_test.cpp random_lines_test.cpp
  sweep_crosscheck_test.cpp misuse_test.cpp summarised_records_test.cpp)
target_link_libraries(pin_tests PRIVATE normgen_test_support normgen_sc_gtest_main normgen_explore)
target_compile_definitions(pin_tests PRIVATE NORMGEN_NETLIST_TABLE="${PROJECT_SOURCE_DIR}/model/pin/netlist.txt")
gtest_discover_tests(pin_tests NO_PRETTY_VALUES TEST_FILTER "-Regression*" PROPERTIES LABELS "integration")
gtest_discover_tests(pin_tests NO_PRETTY_VALUES TEST_FILTER "Regression*" PROPERTIES LABELS "regression")

# The leaf blocks alone, each test its own elaboration (and process).
add_executable(pin_block_tests blocks_test.cpp pin_bundle_test.cpp process_test.cpp)
target_link_libraries(pin_block_tests PRIVATE normgen_pin normgen_sc_gtest_main)
gtest_discover_tests(pin_block_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")
