#version 300 es
in vec4 a_position;
in vec3 a_normal;

uniform mat4 u_worldViewProjection;
uniform mat4 u_world;
uniform mat4 u_worldInverseTranspose;
uniform vec4 u_reverseLightDirection;  // w = 0
uniform vec4 u_viewWorldPosition;      // w = 1
uniform vec4 u_color;
uniform vec4 u_lightColor;
uniform vec4 u_material;               // ka, kd, ks, shininess

out vec4 v_color;

void main() {
  gl_Position = u_worldViewProjection * a_position;
  vec3 normal = normalize((u_worldInverseTranspose * vec4(a_normal, 0.0)).xyz);
  vec3 surfaceWorldPosition = (u_world * a_position).xyz;
  vec3 surfaceToLight = normalize(u_reverseLightDirection.xyz);
  vec3 surfaceToView = normalize(u_viewWorldPosition.xyz - surfaceWorldPosition);
  float light = clamp(dot(normal, surfaceToLight), 0.0, 1.0);
  vec3 r = reflect(-surfaceToLight, normal);
  float specular = pow(clamp(dot(r, surfaceToView), 0.0, 1.0), u_material.w);
  v_color = vec4((u_material.x + u_material.y * light) * u_color.rgb * u_lightColor.rgb
                 + u_material.z * specular * u_lightColor.rgb, 1.0);
}
