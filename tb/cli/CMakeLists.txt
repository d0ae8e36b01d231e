add_library(normgen_cli STATIC command_line.cpp device_options.cpp error_line.cpp)
target_include_directories(normgen_cli PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_cli PUBLIC normgen_ref normgen_explore normgen_output normgen_run)

add_executable(normgen main.cpp command_compare.cpp command_netlist.cpp command_ref.cpp command_render.cpp command_run.cpp command_sweep.cpp command_verilog.cpp command_widths.cpp)
target_link_libraries(normgen PRIVATE normgen_cli normgen_explore normgen_output normgen_render normgen_report normgen_rtl normgen_run normgen_tb normgen_tlm_tb normgen::systemc)
set_target_properties(normgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(normgen PRIVATE NORMGEN_VERSION="${PROJECT_VERSION}")
