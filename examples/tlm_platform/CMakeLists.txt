# A small virtual platform around normgen's TLM-2.0 model, built only against an installed normgen:
#   cmake -S examples/tlm_platform -B build-platform -DCMAKE_PREFIX_PATH=<normgen's install prefix>
cmake_minimum_required(VERSION 3.25)
project(normgen_tlm_platform LANGUAGES CXX)

find_package(normgen 0.1 CONFIG REQUIRED)

add_executable(tlm_platform main.cpp cpu.cpp bus.cpp memory.cpp)
target_link_libraries(tlm_platform PRIVATE normgen::tlm)
