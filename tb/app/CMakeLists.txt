# The normgen command line (docs/architecture.md): per command a folder, its command.cpp declaring
# the options and its session doing the work; common/ what several commands share.

# The SystemC-free declarations and readers of the options (common/command_line, device_options,
# device_request, option, field_text, sweep/grid_options) are compiled into the Python module too (python/).
add_library(normgen_app STATIC
  common/clock_request.cpp common/command_line.cpp common/device_options.cpp common/device_request.cpp
  common/field_text.cpp common/model.cpp common/option.cpp common/report_handler.cpp
  compare/options.cpp compare/session.cpp netlist/session.cpp ref/session.cpp
  render/options.cpp render/request.cpp render/session.cpp render/simulated_spans.cpp
  run/delays.cpp run/misuse_plan.cpp run/options.cpp run/pin_model.cpp run/request.cpp run/session.cpp run/tlm_model.cpp
  sweep/grid_options.cpp sweep/session.cpp verilog/session.cpp widths/request.cpp widths/session.cpp)
target_include_directories(normgen_app PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_app PUBLIC normgen_ref normgen_explore normgen_output normgen_render normgen_rtl normgen_report
  normgen_tb normgen_tlm_tb)

add_executable(normgen common/main.cpp compare/command.cpp netlist/command.cpp ref/command.cpp render/command.cpp
  run/command.cpp sweep/command.cpp verilog/command.cpp widths/command.cpp)
target_link_libraries(normgen PRIVATE normgen_app normgen_report normgen_tlm_tb normgen::systemc)
set_target_properties(normgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(normgen PRIVATE NORMGEN_VERSION="${PROJECT_VERSION}")

add_subdirectory(python)
