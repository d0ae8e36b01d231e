# The reports of a run: the text report, the per-pixel CSV, the run report (notes, delays,
# handshake, timing checks, verdict: it prints the testbench's figures, so it stands on
# normgen_tb) and the GTKWave session.
add_library(normgen_report STATIC csv_writer.cpp gtkw_writer.cpp literal_notes.cpp run_report.cpp text_report.cpp
                           timing_report.cpp vcd_landmarks.cpp)
target_include_directories(normgen_report PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_report PUBLIC normgen_ref normgen_tb)
