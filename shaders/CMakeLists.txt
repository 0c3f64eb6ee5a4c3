# Every shader Prism embeds; shaders/common holds the GLSL they include.
prism_add_shaders(
  TARGET prism_shaders
  INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/common"
  SOURCES
    fill_pattern.comp
    fullscreen.vert
    test_downsample.comp
    test_gradient.comp
    test_show_mip.frag
    triangle.vert
    triangle.frag)
