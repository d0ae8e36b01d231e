# Functional coverage (docs/coverage.md): the covergroup mechanics and the UCIS writer (unit), the
# checkers' sampling (integration), and the whole chain through pyucis and tools/coverage.py.
add_executable(coverage_tests covergroup_test.cpp sampling_test.cpp)
target_link_libraries(coverage_tests PRIVATE normgen_tb normgen_tlm_tb normgen_coverage normgen_sc_gtest_main)
gtest_discover_tests(coverage_tests TEST_FILTER "-Regression*" PROPERTIES LABELS "unit")
gtest_discover_tests(coverage_tests TEST_FILTER "Regression*" PROPERTIES LABELS "regression")

add_test(NAME coverage.tool
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m pytest -q -p no:cacheprovider
                 --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest test_coverage_tool.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(coverage.tool PROPERTIES LABELS "integration" TIMEOUT 600
  ENVIRONMENT "NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools;NORMGEN_BINARY=$<TARGET_FILE:normgen>;NORMGEN_COVERAGE_TESTS=$<TARGET_FILE:coverage_tests>;NORMGEN_PLAN=${PROJECT_SOURCE_DIR}/docs/coverage.md;PYTHONDONTWRITEBYTECODE=1")

# The steps of the coverage workflows (CMakePresets.json): empty a suite's database directory
# before it runs, merge and report it after. Label coverage-step: in no suite of their own.
set(coverage_python ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/coverage.py)
foreach(suite default regression)
  set(dir ${PROJECT_BINARY_DIR}/coverage/${suite})
  add_test(NAME coverage.reset_${suite} COMMAND ${CMAKE_COMMAND} -E rm -rf ${dir}/db)
  set(report_dir ${dir})
  set(closure "")
  if(suite STREQUAL "regression")
    set(report_dir ${PROJECT_BINARY_DIR}/coverage)
    set(closure --require-closure)
  endif()
  add_test(NAME coverage.report_${suite}
           COMMAND ${coverage_python} ${dir}/db --out ${report_dir} --plan ${PROJECT_SOURCE_DIR}/docs/coverage.md
                   --plan-name ${suite} ${closure})
  set_tests_properties(coverage.reset_${suite} coverage.report_${suite} PROPERTIES LABELS "coverage-step")
endforeach()

# Directed closure runs (regression): every bin of line, misuse, configuration and the delay
# profiles, steered through normgen run where the random generators leave holes.
add_test(NAME coverage.closure
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m pytest -q -p no:cacheprovider
                 --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-closure test_coverage_closure.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(coverage.closure PROPERTIES LABELS "regression" TIMEOUT 1200
  ENVIRONMENT "NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools;NORMGEN_BINARY=$<TARGET_FILE:normgen>;NORMGEN_PLAN=${PROJECT_SOURCE_DIR}/docs/coverage.md;NORMGEN_RTL_CACHE=${PROJECT_BINARY_DIR}/rtl_cache;PYTHONDONTWRITEBYTECODE=1")
