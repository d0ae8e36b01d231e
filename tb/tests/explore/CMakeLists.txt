add_executable(explore_tests
  angle_squared_test.cpp
  form_registry_test.cpp
  forms_accuracy_test.cpp
  lane_engine_test.cpp
  line_metrics_test.cpp
  list_parse_test.cpp
  patent_crosscheck_test.cpp
  sweep_cli_test.cpp
  sweep_csv_test.cpp
  sweep_shard_test.cpp
  sweep_shard_cli_test.cpp
  widths_cli_test.cpp
  worker_pool_test.cpp
  ../cli/run_binary.cpp)
target_link_libraries(explore_tests PRIVATE normgen_explore GTest::gtest_main)
target_include_directories(explore_tests PRIVATE ${PROJECT_SOURCE_DIR}/tb)
target_compile_definitions(explore_tests PRIVATE
  NORMGEN_BINARY="$<TARGET_FILE:normgen>"
  NORMGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(explore_tests normgen)
gtest_discover_tests(explore_tests NO_PRETTY_VALUES TEST_FILTER "-*Regression*" PROPERTIES LABELS "unit")
gtest_discover_tests(explore_tests NO_PRETTY_VALUES TEST_FILTER "*Regression*" PROPERTIES LABELS "regression")

# The plotting scripts on a tiny sweep, in the project venv that tools/setup.sh creates.
add_test(NAME explore_plots_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plots_smoke_test.sh $<TARGET_FILE:normgen> ${PROJECT_SOURCE_DIR}/.venv/bin/python
          ${PROJECT_SOURCE_DIR}/tools/plots ${CMAKE_CURRENT_BINARY_DIR}/plots_smoke)
set_tests_properties(explore_plots_smoke PROPERTIES LABELS "integration")

# tools/cluster_sweep.py on a 2-worker Dask LocalCluster against one normgen process.
foreach(mode identical bad-input worker-killed)
  add_test(NAME cluster_sweep_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster_sweep_test.sh $<TARGET_FILE:normgen> ${PROJECT_SOURCE_DIR}/.venv/bin/python
            ${PROJECT_SOURCE_DIR}/tools/cluster_sweep.py ${CMAKE_CURRENT_BINARY_DIR}/cluster_sweep_${mode} ${mode})
  set_tests_properties(cluster_sweep_${mode} PROPERTIES LABELS "integration" TIMEOUT 120)
endforeach()

# The certified-widths engine: the bound against measured errors, the chooser against scans.
add_executable(bound_tests error_bound_test.cpp lookahead_form_test.cpp new_forms_test.cpp span_domain_test.cpp
  width_chooser_test.cpp)
target_link_libraries(bound_tests PRIVATE normgen_explore GTest::gtest_main)
gtest_discover_tests(bound_tests NO_PRETTY_VALUES TEST_FILTER "-*Regression*" PROPERTIES LABELS "unit")
gtest_discover_tests(bound_tests NO_PRETTY_VALUES TEST_FILTER "*Regression*" PROPERTIES LABELS "regression")

# The area-rate fronts of the certified configurations, for docs/figures/area_rate.png
# (tools/plots/plot_area_rate.py).
add_executable(certified_front certified_front.cpp)
target_link_libraries(certified_front PRIVATE normgen_explore)
