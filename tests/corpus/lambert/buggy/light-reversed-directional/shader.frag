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
        L = normalize(-lightDirection);  // BUG: points from the light, lightDirection already points to it
    } else {
        L = normalize(lightPosition - worldPos);
    }
    float diffuse = max(dot(N, L), 0.0);
    fragColor = vec4(objectColor * diffuse, 1.0);
}
