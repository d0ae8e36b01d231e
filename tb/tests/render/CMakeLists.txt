add_executable(render_tests rasteriser_test.cpp span_device_test.cpp surface_test.cpp)
target_link_libraries(render_tests PRIVATE normgen_render GTest::gtest_main)
gtest_discover_tests(render_tests PROPERTIES LABELS "unit")
