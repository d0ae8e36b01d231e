# `normgen run` and `normgen render --model pin|tlm` as library calls: a request through a
# SystemC model, the outcome for the report, the output files of a run.
add_library(normgen_run STATIC compare_session.cpp field_text.cpp misuse_plan.cpp ref_session.cpp render_session.cpp run_pin.cpp run_session.cpp run_timing.cpp run_tlm.cpp simulated_spans.cpp sweep_session.cpp widths_session.cpp)
target_include_directories(normgen_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(normgen_run PUBLIC normgen_run_report normgen_output normgen_render normgen_tlm_tb)
