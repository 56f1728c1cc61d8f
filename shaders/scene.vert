#version 430 core
// pilsim scene pass: world-space position and normal, and the position in the light's
// clip space for the shadow lookup
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat4 u_light_view_projection;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_eye;
out vec4 v_light_clip;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  vec4 eye = u_view * world;
  v_world = world.xyz;
  v_eye = eye.xyz;
  v_normal = normalize(u_normal_matrix * a_normal);
  v_light_clip = u_light_view_projection * world;
  gl_Position = u_projection * eye;
}
