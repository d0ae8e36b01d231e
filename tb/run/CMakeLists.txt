# Every `normgen` command as library calls: its options (as given) into a request, the request
# through the reference arithmetic or a SystemC model, the outcome for the report, the output files.
add_library(normgen_run STATIC compare_session.cpp device_request.cpp field_text.cpp misuse_plan.cpp netlist_session.cpp
  option_values.cpp ref_session.cpp render_request.cpp report_handler.cpp render_session.cpp run_command.cpp run_pin.cpp run_session.cpp
  run_timing.cpp run_tlm.cpp simulated_spans.cpp sweep_grid_options.cpp sweep_session.cpp timing_request.cpp verilog_session.cpp widths_session.cpp)
target_include_directories(normgen_run PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_run PUBLIC normgen_report normgen_output normgen_render normgen_rtl normgen_tb normgen_tlm_tb)
