# TLM side of the testbench: the TLM-to-pin transactor and the line initiator (the TLM test
# sequence that runs unchanged against the TLM model or the transactor), and the example.
add_library(normgen_tlm_tb STATIC line_initiator.cpp outcome_compare.cpp pin_transactor.cpp random_tlm_lines.cpp tlm_bench.cpp)
target_include_directories(normgen_tlm_tb PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_tlm_tb PUBLIC normgen_tlm normgen_tb)

add_executable(tlm_example_initiator example_initiator.cpp)
target_link_libraries(tlm_example_initiator PRIVATE normgen_tlm normgen::systemc)
