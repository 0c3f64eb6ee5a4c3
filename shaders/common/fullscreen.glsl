// One triangle covering the viewport, from gl_VertexIndex 0..2; uv (0,0) at the top left.
#ifndef PRISM_FULLSCREEN_GLSL
#define PRISM_FULLSCREEN_GLSL

vec2 fullscreenUv(int vertexIndex) {
  return vec2((vertexIndex << 1) & 2, vertexIndex & 2);
}

#endif
