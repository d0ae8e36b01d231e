# Shared by the SystemC test suites: an sc_main that runs GoogleTest (an object library, so the
# linker keeps it: libsystemc's main() is what references sc_main), and the pin-level harness.
add_library(normgen_sc_gtest_main OBJECT sc_gtest_main.cpp)
target_link_libraries(normgen_sc_gtest_main PUBLIC normgen::systemc GTest::gtest)

add_library(normgen_test_support STATIC pin_harness.cpp)
target_include_directories(normgen_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_test_support PUBLIC normgen_tb GTest::gtest)
