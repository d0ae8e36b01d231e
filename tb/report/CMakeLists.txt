add_library(normgen_report STATIC bus_format.cpp csv_writer.cpp gtkw_writer.cpp line_record.cpp literal_notes.cpp text_report.cpp
                           vcd_landmarks.cpp)
target_include_directories(normgen_report PUBLIC ${PROJECT_SOURCE_DIR}/tb)
target_link_libraries(normgen_report PUBLIC normgen_ref)

# The report of a simulated run: it prints the testbench's figures, so it stands on normgen_tb.
add_library(normgen_run_report STATIC run_report.cpp timing_report.cpp)
target_link_libraries(normgen_run_report PUBLIC normgen_report normgen_tb)
