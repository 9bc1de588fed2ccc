// The GLSL 3.30 core shaders of robot_renderer.cpp.
#pragma once

#include <string>

namespace sg::shaders {

// Lambert shading of solid shapes: a hemisphere ambient (lighter from above, so up reads as
// up), a sun from a fixed direction whose light the robot's shadow map (shadow_map.h) blocks,
// and a headlight from the eye so faces turned away from the sun keep their shape. As a
// "shadow catcher" it draws only the shadow, for a ground that is not drawn itself.
inline constexpr const char* kLitVertexBody = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
out vec3 v_normal;
out vec3 v_world;
flat out vec3 v_color;  // one colour per tile or shape: no interpolation
#ifdef RECEIVES_SHADOW
uniform mat4 u_shadow_matrix;   // world to shadow-map texture coordinates, [0, 1]^3
uniform float u_shadow_offset;  // m along the normal to look up the map (against acne)
// Where this point is looked up in the shadow map: a little off the surface along its normal,
// so a surface does not shadow itself in depth-quantisation stripes. The sun's projection is
// orthographic (w = 1), so the coordinates are affine in the position and the normal and are
// interpolated exactly; per fragment they would cost a matrix product on llvmpipe.
out vec3 v_shadow;
#endif
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_color = a_color;
#ifdef RECEIVES_SHADOW
  v_shadow = (u_shadow_matrix * vec4(world.xyz + u_shadow_offset * normalize(v_normal), 1.0)).xyz;
#endif
  gl_Position = u_view_projection * world;
}
)";

// Compiled twice (lit_fragment_source): with RECEIVES_SHADOW for what the robot's shadow can
// fall on, without for the rest. A branch would not do: llvmpipe runs both sides of it for a
// block of fragments, and the four filtered lookups were two thirds of a frame. Without a
// caster nearby the lookups give "sunlit", so both variants give the same colours there.
inline constexpr const char* kLitFragmentBody = R"(
in vec3 v_normal;
in vec3 v_world;
flat in vec3 v_color;  // the tile's colour, or the whole shape's (glVertexAttrib3f)
uniform vec3 u_light_direction;  // towards the sun, unit
uniform vec3 u_eye;
uniform float u_alpha;  // 1 for solid shapes; a ghost's (GhostPosture) below
out vec4 frag_color;

#ifdef RECEIVES_SHADOW
in vec3 v_shadow;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;      // 1 / shadow map size
uniform float u_shadow_strength;   // 0: no shadows; 1: no sun at all in the shadow
uniform float u_shadow_catcher;    // > 0: only the shadow, as black at this alpha

// 1 where the sun reaches this point, 0 in the robot's shadow; soft at the edge. Each tap is a
// linear-filtered comparison, 2x2 percentage-closer filtering; SHADOW_TAPS 4 spreads four of
// them 0.75 texel apart for a softer edge (still images), 1 looks up the point alone (the
// interactive frame: a lookup is most of a frame's cost on llvmpipe). Outside the map nothing
// casts a shadow.
float sunlit() {
  vec3 p = v_shadow;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0) return 1.0;
  p.z = min(p.z, 1.0);
#if SHADOW_TAPS == 1
  return texture(u_shadow_map, p);
#else
  float sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    vec2 offset = vec2((i & 1) == 0 ? -0.75 : 0.75, (i & 2) == 0 ? -0.75 : 0.75);
    sum += texture(u_shadow_map, vec3(p.xy + offset * u_shadow_texel, p.z));
  }
  return sum * 0.25;
#endif
}
#endif

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float sun = max(dot(n, u_light_direction), 0.0);
#ifdef RECEIVES_SHADOW
  float lit = u_shadow_strength > 0.0 ? sunlit() : 1.0;
  if (u_shadow_catcher > 0.0) {
    frag_color = vec4(0.0, 0.0, 0.0, u_shadow_catcher * (1.0 - lit));
    return;
  }
  sun *= 1.0 - u_shadow_strength * (1.0 - lit);
#endif
  vec3 to_eye = normalize(u_eye - v_world);
  float ambient = mix(0.22, 0.36, 0.5 + 0.5 * n.z);
  float head = max(dot(n, to_eye), 0.0);
  vec3 c = v_color * (ambient + 0.50 * sun + 0.32 * head);
  frag_color = vec4(min(c, vec3(1.0)), u_alpha);
}
)";

// The lit program's sources: with RECEIVES_SHADOW (and shadow_taps lookups of the map per
// fragment, 1 or 4) or without any lookup.
inline std::string lit_shader_prefix(bool receives_shadow, int shadow_taps) {
  std::string prefix = "#version 330 core\n";
  if (receives_shadow)
    prefix += "#define RECEIVES_SHADOW\n#define SHADOW_TAPS " + std::to_string(shadow_taps) + "\n";
  return prefix;
}
inline std::string lit_vertex_source(bool receives_shadow, int shadow_taps) {
  return lit_shader_prefix(receives_shadow, shadow_taps) + kLitVertexBody;
}
inline std::string lit_fragment_source(bool receives_shadow, int shadow_taps) {
  return lit_shader_prefix(receives_shadow, shadow_taps) + kLitFragmentBody;
}

// Depth only: the robot seen from the sun, into the shadow map.
inline constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_projection;
void main() {
  gl_Position = u_view_projection * (u_model * vec4(a_position, 1.0));
}
)";

inline constexpr const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

// One colour, optionally fading out with the distance from a centre (the grid's edge) and where
// its plane is seen edge-on (there, one-pixel lines would merge into a dark band).
inline constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_view_projection;
out vec3 v_world;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  gl_Position = u_view_projection * world;
}
)";

inline constexpr const char* kFlatFragment = R"(#version 330 core
in vec3 v_world;
uniform vec4 u_color;
uniform vec3 u_fade_center;
uniform float u_fade_radius;  // 0: no fade
uniform vec3 u_fade_normal;   // the plane's normal
uniform vec3 u_eye;
out vec4 frag_color;
void main() {
  float a = u_color.a;
  if (u_fade_radius > 0.0) {
    a *= 1.0 - smoothstep(0.5 * u_fade_radius, u_fade_radius, distance(v_world, u_fade_center));
    a *= smoothstep(0.04, 0.25, abs(dot(normalize(u_eye - v_world), u_fade_normal)));
  }
  frag_color = vec4(u_color.rgb, a);
}
)";

}  // namespace sg::shaders
