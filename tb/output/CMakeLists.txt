# Output files of the command line (issue 17): checked targets, atomic files written through
# unique temporaries, the VCD tracer's FIFO, cleanup on signals, checked standard output.
add_library(normgen_output STATIC atomic_file.cpp fd_streambuf.cpp fst_convert.cpp output_set.cpp output_target.cpp
  standard_output.cpp temporaries.cpp vcd_capture.cpp)
target_include_directories(normgen_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(normgen_output PUBLIC normgen_ref Threads::Threads)
