# protean_render: pixels. OSMesa offscreen OpenGL, PNG output, trajectory images.
add_library(protean_render
  canvas_2d.cpp
  image.cpp
  offscreen_context.cpp
  run_folder_plot.cpp
  frame_writer.cpp
  scene_renderer.cpp
  xy_chart.cpp
  trajectory_plot.cpp
)
target_include_directories(protean_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(protean_render PUBLIC protean_sim PRIVATE PkgConfig::OSMESA PkgConfig::LIBPNG protean_stb)
protean_target_defaults(protean_render)
# stb's headers are not ours to warn about.
set_source_files_properties(canvas_2d.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-missing-field-initializers;-Wno-unused-function")
