#version 300 es
precision highp float;

in vec3 v_normal;
in vec3 v_surfaceToLight;
in vec3 v_surfaceToView;

uniform vec4 u_color;
uniform vec3 u_lightColor;
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_specular;
uniform float u_shininess;

out vec4 outColor;

void main() {
  vec3 normal = normalize(v_normal);
  vec3 surfaceToLightDirection = normalize(v_surfaceToLight);
  vec3 surfaceToViewDirection = normalize(v_surfaceToView);
  vec3 reflected = reflect(-surfaceToLightDirection, normal);

  float light = max(dot(normal, surfaceToLightDirection), 0.0);
  float specular = 0.0;
  if (light > 0.0) {
    specular = pow(max(dot(reflected, surfaceToViewDirection), 0.0), u_shininess);
  }

  outColor = u_color;
  outColor.rgb *= (u_ambient + u_diffuse * light) * u_lightColor;
  outColor.rgb += u_specular * specular * u_lightColor;
}
