// three.js ShaderMaterial: the prelude declares the built-ins.

varying vec3 vWorldPosition;
varying vec3 vNormal;

void main() {
    vec4 worldPos = modelMatrix * vec4(position, 1.0);
    vWorldPosition = worldPos.xyz;
    vNormal = transpose(inverse(mat3(modelMatrix))) * normal;
    gl_Position = projectionMatrix * viewMatrix * worldPos;
}
