#version 460
// Graph test consumer: shows one level of the chain (nearest), sampled through a view
// of the whole chain.
layout(set = 0, binding = 0) uniform sampler2D chain;
layout(push_constant) uniform Push {
  float lod;
} push;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() {
  color = textureLod(chain, uv, push.lod);
}
