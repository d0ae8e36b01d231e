# The judges against the faults they exist for (docs/testing.md): the scoreboard fed faulty
# strobes, every checker's every finding kind provoked by a scripted device, and the checkers on
# the pin-level device.
add_executable(judge_tests scoreboard_test.cpp handshake_findings_test.cpp protocol_findings_test.cpp
                           timing_findings_test.cpp pin_script.cpp)
target_include_directories(judge_tests PRIVATE ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(judge_tests PRIVATE normgen_tb normgen_sc_gtest_main GTest::gtest)
gtest_discover_tests(judge_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")

add_executable(judge_device_tests judges_device_test.cpp)
target_link_libraries(judge_device_tests PRIVATE normgen_test_support normgen_sc_gtest_main)
gtest_discover_tests(judge_device_tests NO_PRETTY_VALUES PROPERTIES LABELS "integration")
