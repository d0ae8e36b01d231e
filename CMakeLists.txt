cmake_minimum_required(VERSION 3.25)
project(normgen VERSION 0.1.0 LANGUAGES CXX)

# Debian's libsystemc 2.3.4 is built as C++17; another standard fails to link.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

# The model layer and the Python module alone, without SystemC and the testbench: what
# `pip install .` builds (pyproject.toml), in a minute rather than the whole project's build.
option(NORMGEN_MODULE_ONLY "only the SystemC-free model libraries and the Python module" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
if(NOT NORMGEN_MODULE_ONLY)
  include(FindSystemCPkg)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)  # Debian nlohmann-json3-dev: the benchmark JSON
  include(GoogleTest)
endif()

# Model headers are included as <normgen/<layer>/x.hpp>, inside the project as after `cmake --install`:
# the build tree's include root holds normgen -> model/.
include(GNUInstallDirs)
set(NORMGEN_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${NORMGEN_INCLUDE_ROOT})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/model ${NORMGEN_INCLUDE_ROOT}/normgen SYMBOLIC)

add_subdirectory(model)
if(NOT NORMGEN_MODULE_ONLY)
  add_subdirectory(tb)
  include(NormgenInstall)
else()
  add_subdirectory(tb/app/python)  # the module alone (tb/app adds it in a full build)
endif()
