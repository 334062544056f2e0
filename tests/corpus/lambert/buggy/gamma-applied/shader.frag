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
    float diffuse = max(dot(N, L), 0.0);
    vec3 color = objectColor * diffuse;
    fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);  // BUG: gamma-encodes the output
}
