# protean_render: pixels. OSMesa offscreen OpenGL, PNG output, trajectory images.
add_library(protean_render
  canvas_2d.cpp
  font.cpp
  gl_api.cpp
  image.cpp
  offscreen_context.cpp
  run_folder_plot.cpp
  frame_writer.cpp
  scene_renderer.cpp
  xy_chart.cpp
  trajectory_plot.cpp
)
protean_library_includes(protean_render)
# OSMesa's headers only: the library is loaded at run time by gl_api.cpp, on first use.
target_include_directories(protean_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(protean_render PUBLIC protean_sim PRIVATE PkgConfig::LIBPNG protean_stb ${CMAKE_DL_LIBS})
protean_target_defaults(protean_render)
# Text: DejaVu Sans from Debian's fonts-dejavu-core (tools/install_deps.sh installs it).
find_file(PROTEAN_FONT_FILE DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH REQUIRED)
target_compile_definitions(protean_render PRIVATE PROTEAN_FONT_FILE="${PROTEAN_FONT_FILE}")
# stb's headers are not ours to warn about.
set_source_files_properties(font.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-missing-field-initializers;-Wno-unused-function;-Wno-sign-conversion;-Wno-double-promotion;-Wno-cast-qual;-Wno-old-style-cast;-Wno-useless-cast")
