# The Python tools' command lines (tools/): full --help everywhere.
add_test(NAME tools.help
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m unittest -v test_tools_help
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools.help PROPERTIES LABELS "integration" ENVIRONMENT "NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools")

# tools/cluster_sweep.py's output rules, failures and signals under pytest (docs/robustness.md).
add_test(NAME tools.cluster_sweep_robustness
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest test_cluster_sweep.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools.cluster_sweep_robustness PROPERTIES LABELS "integration" TIMEOUT 300
  ENVIRONMENT "NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools;NORMGEN_BINARY=$<TARGET_FILE:normgen>;PYTHONDONTWRITEBYTECODE=1")

# The mutation catalogue (tb/tests/mutants/, docs/testing.md): the tool's checks in the default
# suite; the full run (a build and the covering tests per mutant: CPU-heavy) only on request.
add_test(NAME tools.mutation_tool
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m unittest -v test_mutation_tool
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools.mutation_tool PROPERTIES LABELS "unit"
  ENVIRONMENT "NORMGEN_TOOLS=${PROJECT_SOURCE_DIR}/tools;NORMGEN_MUTANTS=${PROJECT_SOURCE_DIR}/tb/tests/mutants")
add_test(NAME mutation
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/tools/mutation.py --jobs 2 --fast)
# Its scratch worktree in this build tree: under ccache's base_dir when the build is, so the
# unmutated objects come from the cache.
# Mutants break the device on purpose: their runs write no functional coverage (docs/coverage.md).
set_tests_properties(mutation PROPERTIES LABELS "regression;mutation" TIMEOUT 14400
  ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR};NORMGEN_COVERAGE_DIR=")

# Docs that run: every sh block of README.md and docs/*.md in a scratch directory against this
# build, its shown output compared; blocks marked slow run under the regression label.
foreach(label default regression)
  add_test(NAME docs.commands_${label}
           COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m unittest -v test_docs_commands
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(docs.commands_${label} PROPERTIES TIMEOUT 3600
    ENVIRONMENT "NORMGEN_SOURCE=${PROJECT_SOURCE_DIR};NORMGEN_BUILD=${PROJECT_BINARY_DIR};NORMGEN_DOCS_LABEL=${label};NORMGEN_RTL_CACHE=${PROJECT_BINARY_DIR}/rtl_cache;PYTHONDONTWRITEBYTECODE=1")
endforeach()
set_tests_properties(docs.commands_default PROPERTIES LABELS "integration")
set_tests_properties(docs.commands_regression PROPERTIES LABELS "regression")

# The C++ format (.clang-format, tools/format.sh): every source of model/, tb/ and examples/ is
# formatted. clang-tidy (.clang-tidy) over every model/ layer, under the regression label.
add_test(NAME lint.format COMMAND ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
set_tests_properties(lint.format PROPERTIES LABELS "unit;lint")
add_test(NAME lint.clang_tidy COMMAND ${PROJECT_SOURCE_DIR}/tools/lint.sh ${PROJECT_BINARY_DIR})
set_tests_properties(lint.clang_tidy PROPERTIES LABELS "regression;lint" TIMEOUT 1800)
