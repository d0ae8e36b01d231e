# The Python tools' command lines (tools/): full --help everywhere.
add_test(NAME tools.help
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m unittest -v test_tools_help
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools.help PROPERTIES LABELS "integration" ENVIRONMENT "NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools")
