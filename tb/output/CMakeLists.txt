# Output files of the command line (docs/robustness.md): checked targets, atomic files written through
# unique temporaries, cleanup on signals, checked standard output.
add_library(normgen_output STATIC atomic_file.cpp fd_streambuf.cpp fst_convert.cpp output_set.cpp output_target.cpp
  standard_output.cpp)
target_include_directories(normgen_output PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_output PUBLIC normgen_ref normgen_system)
