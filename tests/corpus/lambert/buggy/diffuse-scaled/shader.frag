#version 300 es
// Lambert, fragment stage: objectColor * max(<N, L>, 0) for a point or a
// directional light.
precision highp float;

in vec3 worldPos;
in vec3 worldNormal;

uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 N = normalize(worldNormal);
    vec3 L;
    if (directionalLight) {
        L = normalize(lightDirection);
    } else {
        L = normalize(lightPosition - worldPos);
    }
    float diffuse = 0.5 * max(dot(N, L), 0.0);  // BUG: a stray factor 0.5 on the diffuse term
    fragColor = vec4(objectColor * diffuse, 1.0);
}
