# Every shader Prism embeds; shaders/common holds the GLSL they include.
prism_add_shaders(
  TARGET prism_shaders
  INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/common"
  SOURCES
    brdf_lut.comp
    capture.frag
    capture.vert
    capture_layered.vert
    capture_sky.frag
    capture_sky.vert
    capture_sky_layered.vert
    cube_probe.comp
    cube_to_environment.comp
    downsample.comp
    environment_tiles.comp
    environment_to_cube.comp
    fill_pattern.comp
    forward.frag
    forward.tesc
    forward.tese
    forward.vert
    forward_displaced.vert
    forward_parallax.frag
    fullscreen.vert
    irradiance_cube.comp
    sh9_project.comp
    sh9_reduce.comp
    skybox.frag
    skybox.vert
    specular_prefilter.comp
    specular_tiles.comp
    test_downsample.comp
    test_gradient.comp
    test_show_mip.frag
    tonemap.frag
    triangle.vert
    triangle.frag)
