# The benchmark's JSON (tb/bench/bench_json): what the children print and the orchestrator reads.
add_executable(bench_json_tests bench_json_test.cpp)
target_link_libraries(bench_json_tests PRIVATE normgen_bench_json GTest::gtest_main)
gtest_discover_tests(bench_json_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")
