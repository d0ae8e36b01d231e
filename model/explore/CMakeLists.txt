# Bit-width exploration (docs/exploration.md): the sweep engine, its metrics, the alternative
# recurrence forms and the prior-art models. Plain C++ on top of normgen_ref, no SystemC.
add_library(normgen_explore STATIC
  adversarial_search.cpp
  csv_cells.cpp
  deering_form.cpp
  depth_model.cpp
  error_bound.cpp
  feedback_form.cpp
  form.cpp
  form_registry.cpp
  gate_cost.cpp
  ideal_line.cpp
  lane_engine.cpp
  linear_interpolator.cpp
  linear_renorm_form.cpp
  line_metrics.cpp
  list_parse.cpp
  lookahead_form.cpp
  line_file.cpp
  lyon_form.cpp
  patent_form.cpp
  reinsch_form.cpp
  reinsch_scaled_form.cpp
  restart_form.cpp
  setup_unit_cost.cpp
  slerp_form.cpp
  sweep.cpp
  sweep_csv.cpp
  sweep_grid.cpp
  sweep_shard.cpp
  width_chooser.cpp
  widths_csv.cpp
  widths_query.cpp
  widths_table.cpp)
# The lane engine: the vectoriser may evaluate both arms of its selects (it assumes no FP trap is
# observed; every result is the same IEEE value), sqrt needs no errno (its argument is a sum of
# squares), and no multiply-add is fused in its AVX-512 and AVX2 functions, so each lane rounds
# as LineMetrics does.
set_source_files_properties(lane_engine.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno;-ffp-contract=off")
set_source_files_properties(line_metrics.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")  # its atan2, as the lanes'
target_include_directories(normgen_explore PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(normgen_explore PUBLIC normgen_ref Threads::Threads)
