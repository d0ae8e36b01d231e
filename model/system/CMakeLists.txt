# What every layer asks of the operating system: child processes that end with normgen (vcd2fst,
# verilator, the compiler) and temporaries removed on every exit path and signal.
add_library(normgen_system STATIC child_process.cpp temporaries.cpp)
target_include_directories(normgen_system PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
