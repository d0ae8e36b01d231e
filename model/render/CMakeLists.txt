# The scanline renderer (docs/render.md): procedural surfaces, Phong shading, spans
# through the device's reference arithmetic. Plain C++ on top of normgen_explore, no SystemC.
add_library(normgen_render STATIC
  icosphere.cpp
  mesh.cpp
  rasteriser.cpp
  render_csv.cpp
  render_summary.cpp
  scene.cpp
  shading.cpp
  slerp.cpp
  span_device.cpp
  surface.cpp
  view.cpp)
target_include_directories(normgen_render PUBLIC $<BUILD_INTERFACE:${NORMGEN_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(normgen_render PUBLIC normgen_explore)
