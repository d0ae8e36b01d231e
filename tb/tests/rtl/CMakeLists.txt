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
