uniform vec3 uLightPosition;
uniform vec3 uLightColor;
uniform vec3 uColor;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
uniform float uShininess;

varying vec3 vColor;

void main() {
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    vec3 N = normalize(normalMatrix * normal);
    vec3 lightView = (viewMatrix * vec4(uLightPosition, 1.0)).xyz;
    vec3 L = normalize(lightView - mvPosition.xyz);
    vec3 V = normalize(-mvPosition.xyz);
    vec3 R = reflect(-L, N);
    float diff = max(dot(N, L), 0.0);
    float spec = pow(max(dot(R, V), 0.0), uShininess);
    vColor = (uAmbient + uDiffuse * diff) * uColor * uLightColor + uSpecular * spec * uLightColor;
    gl_Position = projectionMatrix * mvPosition;
}
