# The renderer (sim/render) and `dsloc render` through the program.
dsloc_add_test(dsloc_render_tests
  SOURCES
    cli_render_closed_loop_test.cc
    cli_render_test.cc
    ffmpeg_encoder_test.cc
    frame_renderer_test.cc
    mp4_faststart_test.cc
    net_panel_test.cc
    shared_library_test.cc
    video_pipeline_test.cc
  LIBS dsloc_render opencv_videoio opencv_imgcodecs)
target_compile_definitions(dsloc_render_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_render_tests dsloc)
