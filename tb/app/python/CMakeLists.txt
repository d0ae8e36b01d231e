# The Python package normgen (docs/python.md): pybind11 over the model layer and the SystemC-free
# readers of the command line's options, no SystemC. The package is assembled in
# ${PROJECT_BINARY_DIR}/python/normgen (tests import it from there); `pip install .` (scikit-build-core,
# pyproject.toml) installs it.
option(NORMGEN_PYTHON "the Python module normgen (pybind11 from the Python that builds it, e.g. .venv)" ON)
if(NOT NORMGEN_PYTHON)
  return()
endif()

if(NOT DEFINED Python_EXECUTABLE AND EXISTS ${PROJECT_SOURCE_DIR}/.venv/bin/python)
  set(Python_EXECUTABLE ${PROJECT_SOURCE_DIR}/.venv/bin/python)  # tools/setup.sh's venv, which has pybind11
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(NORMGEN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the Python the module is built for (its tests run it)")
if(NOT pybind11_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir OUTPUT_VARIABLE pybind11_cmakedir
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  set(pybind11_DIR ${pybind11_cmakedir})
endif()
find_package(pybind11 3 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "pybind11 not found for ${Python_EXECUTABLE}: run tools/setup.sh (pybind11 in tools/requirements.txt), "
                      "or configure with -DNORMGEN_PYTHON=OFF to build without the Python module")
endif()

# The readers of the command line's options (the SystemC-free parts of tb/app) and the per-pixel
# CSV writer of tb/report, compiled in: the module reads its keywords through the
# same code as the CLI and writes the same columns.
set(tb_sources ../common/device_request.cpp ../common/field_text.cpp ../common/option.cpp ../common/command_line.cpp ../common/device_options.cpp ${PROJECT_SOURCE_DIR}/tb/output/standard_output.cpp
    ../sweep/grid_options.cpp ../widths/request.cpp ../render/options.cpp ${PROJECT_SOURCE_DIR}/tb/report/csv_writer.cpp)
pybind11_add_module(_normgen MODULE module.cpp options.cpp columns.cpp bind_reference.cpp bind_sweep.cpp bind_widths.cpp
  bind_render.cpp ${tb_sources})
target_include_directories(_normgen PRIVATE ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(_normgen PRIVATE normgen_render)
target_compile_definitions(_normgen PRIVATE NORMGEN_VERSION="${PROJECT_VERSION}")
# The static model libraries go into a shared object.
set_target_properties(normgen_ref normgen_explore normgen_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(package_dir ${PROJECT_BINARY_DIR}/python/normgen)
set_target_properties(_normgen PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_files __init__.py _normgen.pyi py.typed)
set(copied)
foreach(file ${package_files})
  add_custom_command(OUTPUT ${package_dir}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/normgen/${file} ${package_dir}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/normgen/${file})
  list(APPEND copied ${package_dir}/${file})
endforeach()
add_custom_target(normgen_python_files ALL DEPENDS ${copied})
add_dependencies(_normgen normgen_python_files)
# Where the package finds the normgen binary for run() when none is given: this build's (a pip
# build's tree is temporary and has no binary: the source tree's build/ then).
set(binary_dir ${PROJECT_BINARY_DIR})
if(SKBUILD)
  set(binary_dir "")
endif()
file(GENERATE OUTPUT ${package_dir}/_paths.py
     CONTENT "# Written by CMake: the build this package came from.\nsource_dir = \"${PROJECT_SOURCE_DIR}\"\nbinary_dir = \"${binary_dir}\"\n")

if(SKBUILD)  # pip install . : the package into site-packages
  install(TARGETS _normgen LIBRARY DESTINATION normgen)
  list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/normgen/)
  install(FILES ${package_files} ${package_dir}/_paths.py DESTINATION normgen)
endif()
