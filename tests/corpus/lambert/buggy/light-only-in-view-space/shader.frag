#version 300 es
// Lambert per fragment
precision highp float;

in vec3 fragmentPositionWorld;
in vec3 fragmentNormalWorld;

uniform mat4 vMatrix;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 objectColor;

out vec4 fragColor;

void main() {
    vec3 n = normalize(fragmentNormalWorld);
    // light into eye space  (BUG: the normal and the position stay in world space)
    vec3 lightEye = (vMatrix * vec4(lightPosition, 1.0)).xyz;
    vec3 dirEye = mat3(vMatrix) * lightDirection;
    vec3 l = directionalLight ? normalize(dirEye) : normalize(lightEye - fragmentPositionWorld);
    float I_d = clamp(dot(n, l), 0.0, 1.0);
    fragColor = vec4(objectColor * I_d, 1.0);
}
