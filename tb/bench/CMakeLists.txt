# Benchmarks: run by hand (they print ratios against a baseline measured in the same run), not ctest.
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE normgen_explore)
target_include_directories(sweep_bench PRIVATE ${PROJECT_SOURCE_DIR}/tb)
add_library(normgen_bench_json STATIC bench_json.cpp)
target_include_directories(normgen_bench_json PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_bench_json PRIVATE nlohmann_json::nlohmann_json)
add_executable(sim_bench sim_bench.cpp sim_bench_cases.cpp bench_lines.cpp bench_report.cpp
                         child_process.cpp scalar_limit.cpp)
target_link_libraries(sim_bench PRIVATE normgen_bench_json normgen_app normgen_tb normgen_tlm_tb normgen::systemc)
add_executable(widths_bench widths_bench.cpp)
target_link_libraries(widths_bench PRIVATE normgen_app)
