# normgen's pin-level device in a user's own sc_main, driven through the Fig. 5 sequence by the
# user's code and traced to VCD; built only against an installed normgen:
#   cmake -S examples/pin_device -B build-pin -DCMAKE_PREFIX_PATH=<normgen's install prefix>
cmake_minimum_required(VERSION 3.25)
project(normgen_pin_device LANGUAGES CXX)

find_package(normgen 0.1 CONFIG REQUIRED)

add_executable(pin_device main.cpp fig5_driver.cpp clock.cpp)
target_link_libraries(pin_device PRIVATE normgen::pin)
