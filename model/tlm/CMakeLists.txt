# TLM-2.0 model of the device: the shared register front end and the loosely-timed model.
add_library(normgen_tlm STATIC line_timing.cpp normals_tlm_model.cpp register_target.cpp supported_config.cpp)
target_include_directories(normgen_tlm PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(normgen_tlm PUBLIC normgen_ref normgen::systemc)
