# The generated Verilog (docs/rtl.md): lint-clean in every open-point configuration, and
# strobing the same codes as `normgen run` under Icarus and Verilator.
if(NOT NORMGEN_RTL)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)

set(lint ${CMAKE_CURRENT_SOURCE_DIR}/lint_test.sh)
add_test(NAME rtl_lint_corrected COMMAND ${lint} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/lint_corrected)
add_test(NAME rtl_lint_patent_literal
  COMMAND ${lint} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/lint_patent --variant patent --pin27-wiring claim
          --ff41-d qn --start-edge falling --width 7 --cos-width 9 --counter-width 3)
add_test(NAME rtl_lint_widest
  COMMAND ${lint} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/lint_widest --width 48 --cos-width 48 --counter-width 32)
set_tests_properties(rtl_lint_corrected rtl_lint_patent_literal rtl_lint_widest PROPERTIES LABELS "integration")

# name simulator W rounding lines max-pixels label
function(rtl_equivalence name simulator width rounding lines pixels label)
  add_test(NAME rtl_equivalence_${name}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/rtl_equivalence.py --normgen $<TARGET_FILE:normgen>
            --simulator ${simulator} --width ${width} --cos-width ${width} --rounding ${rounding} --lines ${lines}
            --max-pixels ${pixels} --seed ${width} --work ${CMAKE_CURRENT_BINARY_DIR}/equivalence_${name})
  set_tests_properties(rtl_equivalence_${name} PROPERTIES LABELS ${label})
endfunction()
rtl_equivalence(icarus_w16_truncate icarus 16 truncate 20 64 integration)
rtl_equivalence(icarus_w16_nearest icarus 16 nearest 20 64 integration)
rtl_equivalence(verilator_w16_nearest verilator 16 nearest 20 64 integration)
foreach(simulator icarus verilator)
  foreach(width 24 32)
    foreach(rounding truncate nearest)
      rtl_equivalence(${simulator}_w${width}_${rounding} ${simulator} ${width} ${rounding} 300 1024 regression)
    endforeach()
  endforeach()
endforeach()

# Yosys (tools/synth.py): a small configuration by default; docs/rtl.md's table is the regression.
add_test(NAME rtl_synth_small
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/synth_test.sh $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/synth_small ${Python3_EXECUTABLE})
set_tests_properties(rtl_synth_small PROPERTIES LABELS "integration")
add_test(NAME rtl_synth_table
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/synth.py --normgen $<TARGET_FILE:normgen>
          --config 8,8,nearest --config 12,12,nearest --config 16,16,truncate --config 16,16,nearest
          --config 16,24,nearest --config 24,24,nearest
          --work ${CMAKE_CURRENT_BINARY_DIR}/synth_table --csv ${CMAKE_CURRENT_BINARY_DIR}/synth_table.csv)
# The six configurations of docs/rtl.md (32 x 32 runs Yosys for more than an hour here).
set_tests_properties(rtl_synth_table PROPERTIES LABELS "regression" TIMEOUT 3600)

# Claim 4 (docs/exploration.md): Lyon's and Deering's datapaths as Verilog, checked code for code
# against model/explore under Icarus (pipelined and not); their logic depth against the patent's.
add_executable(prior_art_vectors prior_art_vectors.cpp)
target_link_libraries(prior_art_vectors PRIVATE normgen_explore)
add_test(NAME prior_art_rtl_check
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/prior_art_rtl.py --normgen $<TARGET_FILE:normgen>
          --vectors $<TARGET_FILE:prior_art_vectors> --check --no-synth --work ${CMAKE_CURRENT_BINARY_DIR}/prior_art_check)
add_test(NAME prior_art_rtl_check_other_widths
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/prior_art_rtl.py --normgen $<TARGET_FILE:normgen>
          --vectors $<TARGET_FILE:prior_art_vectors> --check --no-synth --pixels 1024 --lyon 16,truncate
          --deering 64,14,12,nearest --seed 7 --work ${CMAKE_CURRENT_BINARY_DIR}/prior_art_check_other)
set_tests_properties(prior_art_rtl_check prior_art_rtl_check_other_widths PROPERTIES LABELS "integration")
add_test(NAME prior_art_rtl_depth
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/prior_art_rtl.py --normgen $<TARGET_FILE:normgen>
          --vectors $<TARGET_FILE:prior_art_vectors> --check --work ${CMAKE_CURRENT_BINARY_DIR}/prior_art_depth
          --csv ${CMAKE_CURRENT_BINARY_DIR}/prior_art_depth.csv)
set_tests_properties(prior_art_rtl_depth PROPERTIES LABELS "regression" TIMEOUT 3600)

# --model rtl (docs/rtl.md). The rtl_model_cache_* tests build the cache entries of the
# configurations the tests use (W = 16/24 x both roundings, W = 24 nearest the default) in
# build/rtl_cache, and the tests that load them run after them (DEPENDS, through
# rtl_model_cache_ready). Not a fixture: a fixture whose set-up failed would turn every dependent
# into "Not Run" and report the cause once; with DEPENDS each dependent still runs, finds its
# entry missing, builds it and fails with the cause itself.
set(rtl_cache ${PROJECT_BINARY_DIR}/rtl_cache)
set(rtl_cache_tests "")
foreach(width 16 24)
  foreach(rounding truncate nearest)
    add_test(NAME rtl_model_cache_w${width}_${rounding}
      COMMAND $<TARGET_FILE:normgen> run --model rtl --pixels 3 --rows 0 --width ${width} --cos-width ${width}
              --rounding ${rounding})
    set_tests_properties(rtl_model_cache_w${width}_${rounding} PROPERTIES LABELS "integration"
      ENVIRONMENT NORMGEN_RTL_CACHE=${rtl_cache} TIMEOUT 300)
    list(APPEND rtl_cache_tests rtl_model_cache_w${width}_${rounding})
  endforeach()
endforeach()

# The tests that load the entries depend on this one (gtest_discover_tests passes one name, not
# a list, through PROPERTIES); it runs after the builds and fails if an entry is missing.
add_test(NAME rtl_model_cache_ready
  COMMAND ${CMAKE_COMMAND} -DCACHE=${rtl_cache} -DENTRIES=4 -P ${CMAKE_CURRENT_SOURCE_DIR}/cache_ready.cmake)
set_tests_properties(rtl_model_cache_ready PROPERTIES LABELS "integration" DEPENDS "${rtl_cache_tests}")
add_executable(rtl_model_tests rtl_model_test.cpp lock_step.cpp)
target_link_libraries(rtl_model_tests PRIVATE normgen_test_support normgen_sc_gtest_main normgen_rtl)
gtest_discover_tests(rtl_model_tests NO_PRETTY_VALUES TEST_FILTER "-*Regression*" PROPERTIES LABELS "integration"
  ENVIRONMENT NORMGEN_RTL_CACHE=${rtl_cache} DEPENDS rtl_model_cache_ready)
gtest_discover_tests(rtl_model_tests NO_PRETTY_VALUES TEST_FILTER "*Regression*" PROPERTIES LABELS "regression"
  ENVIRONMENT NORMGEN_RTL_CACHE=${rtl_cache} DEPENDS rtl_model_cache_ready)

set(cache_test ${CMAKE_CURRENT_SOURCE_DIR}/model_cache_test.sh)
add_test(NAME rtl_model_without_verilator
  COMMAND ${cache_test} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/without_verilator missing)
add_test(NAME rtl_model_build_failure
  COMMAND ${cache_test} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/build_failure failing)
add_test(NAME rtl_model_build_signal
  COMMAND ${cache_test} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/build_signal signal)
set_tests_properties(rtl_model_without_verilator rtl_model_build_failure rtl_model_build_signal PROPERTIES LABELS "integration")
# A damaged entry and a read-only cache, on copies of the populated cache (after rtl_model_cache_ready).
foreach(mode damaged read-only)
  add_test(NAME rtl_model_cache_${mode}
    COMMAND ${cache_test} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/cache_${mode} ${mode} ${rtl_cache})
  set_tests_properties(rtl_model_cache_${mode} PROPERTIES LABELS "integration" DEPENDS rtl_model_cache_ready TIMEOUT 300)
endforeach()
# Two builds of one entry at once (two compilations, ~25 s of both cores).
add_test(NAME rtl_model_cache_concurrent
  COMMAND ${cache_test} $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/cache_concurrent concurrent)
set_tests_properties(rtl_model_cache_concurrent PROPERTIES LABELS "regression" TIMEOUT 600)

add_test(NAME rtl_model_run_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.sh $<TARGET_FILE:normgen> ${CMAKE_CURRENT_BINARY_DIR}/run_cli)
set_tests_properties(rtl_model_run_cli PROPERTIES LABELS "integration" ENVIRONMENT NORMGEN_RTL_CACHE=${rtl_cache}
  DEPENDS rtl_model_cache_ready)
