// The GLSL 3.30 core shaders of robot_renderer.cpp.
#pragma once

#include <string>

namespace sg::shaders {

// Lambert shading of solid shapes: a hemisphere ambient (lighter from above, so up reads as
// up), a sun from a fixed direction whose light the robot's shadow map (shadow_map.h) blocks,
// and a headlight from the eye so faces turned away from the sun keep their shape. As a
// "shadow catcher" it draws only the shadow, for a ground that is not drawn itself.
inline constexpr const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
out vec3 v_normal;
out vec3 v_world;
flat out vec3 v_color;  // one colour per tile or shape: no interpolation
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_color = a_color;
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
out vec4 frag_color;

#ifdef RECEIVES_SHADOW
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_shadow_matrix;      // world to shadow-map texture coordinates, [0, 1]^3
uniform float u_shadow_texel;      // 1 / shadow map size
uniform float u_shadow_offset;     // m along the normal to look up the map (against acne)
uniform float u_shadow_strength;   // 0: no shadows; 1: no sun at all in the shadow
uniform float u_shadow_catcher;    // > 0: only the shadow, as black at this alpha

// 1 where the sun reaches this point, 0 in the robot's shadow; soft at the edge (4 filtered
// taps). Outside the map nothing casts a shadow. The lookup starts a little off the surface,
// along its normal, so a surface does not shadow itself in depth-quantisation stripes.
float sunlit(vec3 n) {
  vec4 s = u_shadow_matrix * vec4(v_world + u_shadow_offset * n, 1.0);
  vec3 p = s.xyz / s.w;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0) return 1.0;
  p.z = min(p.z, 1.0);
  float sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    vec2 offset = vec2((i & 1) == 0 ? -0.75 : 0.75, (i & 2) == 0 ? -0.75 : 0.75);
    sum += texture(u_shadow_map, vec3(p.xy + offset * u_shadow_texel, p.z));
  }
  return sum * 0.25;
}
#endif

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float sun = max(dot(n, u_light_direction), 0.0);
#ifdef RECEIVES_SHADOW
  float lit = u_shadow_strength > 0.0 ? sunlit(n) : 1.0;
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
  frag_color = vec4(min(c, vec3(1.0)), 1.0);
}
)";

inline std::string lit_fragment_source(bool receives_shadow) {
  return std::string("#version 330 core\n") + (receives_shadow ? "#define RECEIVES_SHADOW\n" : "") +
         kLitFragmentBody;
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
