# The Python module normgen (tb/app/python, docs/python.md) under pytest: each function equal to its
# command on the same inputs, bad input, Ctrl-C and the GIL; the example notebook executed.
if(NOT TARGET _normgen)
  return()  # configured with -DNORMGEN_PYTHON=OFF
endif()
set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "NORMGEN_BINARY=$<TARGET_FILE:normgen>" "PYTHONDONTWRITEBYTECODE=1"
    "MPLBACKEND=Agg")
foreach(suite reference_line sweep_widths render errors run interrupt notebook plot_style)
  add_test(NAME python.${suite}
           COMMAND ${NORMGEN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${suite}
                   test_${suite}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${suite} PROPERTIES LABELS "integration" TIMEOUT 300 ENVIRONMENT "${python_env}")
endforeach()
set_tests_properties(python.errors python.plot_style PROPERTIES LABELS "unit")
# `pip install .` into a temporary directory: a build of the model layer, minutes.
add_test(NAME python.pip_install
         COMMAND ${NORMGEN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-pip
                 test_pip_install.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pip_install PROPERTIES LABELS "regression" TIMEOUT 1800 ENVIRONMENT "${python_env}")
