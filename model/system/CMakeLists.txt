# What every layer asks of the operating system: child processes that end with normgen (vcd2fst,
# verilator, the compiler) and temporaries removed on every exit path and signal.
add_library(normgen_system STATIC child_process.cpp temporaries.cpp)
target_include_directories(normgen_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
