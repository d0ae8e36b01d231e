# The testbench's VCD writer: SystemC's VCD format, written in blocks (docs/performance.md).
add_library(normgen_trace STATIC decimal_copy.cpp vcd_writer.cpp)
target_include_directories(normgen_trace PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_trace PUBLIC normgen_ref normgen::systemc)
