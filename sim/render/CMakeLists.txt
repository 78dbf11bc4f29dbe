# dsloc_render: off-screen frames of a run (OSMesa/llvmpipe GL scene, OpenCV text, FFmpeg video).
# The only target that uses GL; nothing below sim/render includes GL headers. OSMesa and FFmpeg
# are opened at run time (shared_library.h), so a dsloc that does not render never loads them.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(Threads REQUIRED)
add_library(dsloc_render STATIC)
target_sources(dsloc_render PRIVATE
  frame_pipeline.cc
  frame_renderer.cc
  ffmpeg_encoder.cc
  mp4_faststart.cc
  net_categories.cc
  net_panel.cc
  osmesa_canvas.cc
  shared_library.cc
  scene_builder.cc
  sim_frame_recorder.cc
  vertex_batch.cc
  video_file.cc
  view_overlay.cc
  world_geometry.cc
)
target_link_libraries(dsloc_render
  PUBLIC dsloc_sim dsloc_core_io opencv_core opencv_imgproc Threads::Threads
  PRIVATE ${CMAKE_DL_LIBS} dsloc_warnings)
# OSMesa and FFmpeg are opened at run time (shared_library.h): their headers, not their libraries.
target_include_directories(dsloc_render PRIVATE ${OSMESA_INCLUDE_DIRS} ${LIBAV_INCLUDE_DIRS})
