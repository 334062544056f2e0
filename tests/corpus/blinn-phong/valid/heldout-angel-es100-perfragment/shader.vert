attribute vec4 vPosition;
attribute vec3 vNormal;
varying vec3 N, L, E;
uniform mat4 modelViewMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
uniform vec4 lightDirection;
uniform bool directionalLight;
void main()
{
    vec3 pos = (modelViewMatrix * vPosition).xyz;
    // light position in eye coordinates; w = 0 for a directional light
    vec4 lightEye = directionalLight ? viewMatrix * lightDirection : viewMatrix * lightPosition;
    if (lightEye.w == 0.0) L = lightEye.xyz;
    else L = lightEye.xyz - pos;
    E = -pos;
    N = normalMatrix * vNormal;
    gl_Position = projectionMatrix * modelViewMatrix * vPosition;
}
