# Timing: delays, timing checks, the race of open point 10, VCD readers and review tools.
set(NORMGEN_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)

add_executable(timing_tests window_check_test.cpp device_timing_test.cpp vcd_edges_test.cpp)
target_link_libraries(timing_tests PRIVATE normgen_tb normgen_sc_gtest_main)
target_compile_definitions(timing_tests PRIVATE NORMGEN_PYTHON="${NORMGEN_PYTHON}"
                                                NORMGEN_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
gtest_discover_tests(timing_tests NO_PRETTY_VALUES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS "integration")

# tools/vcd on a small VCD from `normgen run`: fig5.py, edges.py and the .gtkw session.
add_test(NAME timing.vcd_tools
         COMMAND ${NORMGEN_PYTHON} -m unittest -v test_vcd_tools
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(timing.vcd_tools PROPERTIES LABELS "integration"
                     ENVIRONMENT "NORMGEN=$<TARGET_FILE:normgen>;NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools/vcd;NORMGEN_OUT=${CMAKE_CURRENT_BINARY_DIR}")

# The session as GTKWave shows it, GTKWave under Xvfb (xvfb-run) through its Tcl interface.
add_test(NAME timing.gtkw_in_gtkwave
         COMMAND ${NORMGEN_PYTHON} -m unittest -v test_gtkw_in_gtkwave
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(timing.gtkw_in_gtkwave PROPERTIES LABELS "integration"
                     ENVIRONMENT "NORMGEN=$<TARGET_FILE:normgen>;NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools/vcd")
