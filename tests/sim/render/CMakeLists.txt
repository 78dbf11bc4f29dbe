dsloc_add_test(dsloc_render_tests
  SOURCES
    frame_renderer_test.cc
  LIBS dsloc_render)
