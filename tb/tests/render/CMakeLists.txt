add_executable(render_tests rasteriser_test.cpp span_device_test.cpp surface_test.cpp)
target_link_libraries(render_tests PRIVATE normgen_render GTest::gtest_main)
gtest_discover_tests(render_tests NO_PRETTY_VALUES PROPERTIES LABELS "unit")

# `normgen render` as a user runs it.
add_executable(render_cli_tests render_cli_test.cpp ${PROJECT_SOURCE_DIR}/tb/tests/cli/run_binary.cpp)
target_include_directories(render_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(render_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(render_cli_tests PRIVATE NORMGEN_BINARY="$<TARGET_FILE:normgen>")
add_dependencies(render_cli_tests normgen)
gtest_discover_tests(render_cli_tests NO_PRETTY_VALUES PROPERTIES LABELS "integration")

# tools/render.py, the picture, on small renders in the project venv.
add_test(NAME render_tool
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_tool_test.sh $<TARGET_FILE:normgen> ${PROJECT_SOURCE_DIR}/.venv/bin/python
          ${PROJECT_SOURCE_DIR}/tools ${CMAKE_CURRENT_BINARY_DIR}/render_tool)
set_tests_properties(render_tool PROPERTIES LABELS "integration")
