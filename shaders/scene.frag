#version 430 core
// pilsim scene pass: one key light with a shadow map (4-tap bilinear PCF) plus ambient, Blinn-Phong
// with the material's roughness; writes colour, linear depth in metres and the instance id
in vec3 v_world;
in vec3 v_normal;
in vec3 v_eye;
in vec4 v_light_clip;

uniform vec3 u_colour;
uniform float u_roughness;
uniform uint u_instance;
uniform bool u_unlit;
uniform vec3 u_light_dir;      // from the light towards the scene, unit
uniform vec3 u_light_colour;
uniform vec3 u_ambient;
uniform vec3 u_camera_pos;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;

layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_instance;

float lit_fraction(vec3 n) {
  vec3 p = v_light_clip.xyz / v_light_clip.w * 0.5 + 0.5;
  if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
  // slope-scaled, in proportion to the texel (tuned on a 2048² map): a coarser map needs more
  float bias = max(0.0015 * (1.0 - dot(n, -u_light_dir)), 0.0004) * (u_shadow_texel * 2048.0);
  // four bilinear comparison taps half a texel off the centre: a 3x3-texel footprint filtered
  // in hardware (16 depth fetches, not the 36 of nine taps: issue 16, for llvmpipe)
  float sum = 0.0;
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy)
      sum += texture(u_shadow_map,
                     vec3(p.xy + (vec2(dx, dy) - 0.5) * u_shadow_texel, p.z - bias));
  return sum / 4.0;
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_camera_pos - v_world);
  // two-sided: a face seen from behind (thin parts, open meshes) is lit on the side seen. The
  // face's winding decides, not the smoothed normal: near a silhouette that normal turns away
  // from the camera on faces that still face it, and flipping it there darkened the outline
  if (!gl_FrontFacing) n = -n;
  vec3 c = u_colour;  // unlit: shown as given
  if (!u_unlit) {
    vec3 base = pow(u_colour, vec3(2.2));  // material colours are sRGB
    vec3 l = -u_light_dir;
    float diffuse = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float r = clamp(u_roughness, 0.05, 1.0);
    float shininess = 2.0 / (r * r * r * r) - 2.0;
    float specular = (1.0 - r) * pow(max(dot(n, h), 0.0), clamp(shininess, 1.0, 512.0));
    float shadow = diffuse > 0.0 ? lit_fraction(n) : 0.0;
    c = base * u_ambient + shadow * u_light_colour * (base * diffuse + 0.5 * specular);
    c = pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2));
  }
  o_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
  o_depth = -v_eye.z;
  o_instance = u_instance;
}
