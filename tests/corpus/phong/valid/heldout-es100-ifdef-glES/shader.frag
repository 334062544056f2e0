#ifdef GL_ES
precision mediump float;
#endif
varying vec3 vPosition;
varying vec3 vTransformedNormal;
uniform vec3 lightPosition;
uniform vec3 lightDirection;
uniform bool directionalLight;
uniform vec3 cameraPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
void main(void) {
    vec3 normal = normalize(vTransformedNormal);
    vec3 lightDir;
    if (directionalLight) {
        lightDir = normalize(lightDirection);
    } else {
        lightDir = normalize(lightPosition - vPosition);
    }
    vec3 eyeDirection = normalize(cameraPosition - vPosition);
    vec3 reflectionDirection = normalize(2.0 * dot(normal, lightDir) * normal - lightDir);
    float specularLightWeighting = pow(clamp(dot(reflectionDirection, eyeDirection), 0.0, 1.0), shininess);
    float diffuseLightWeighting = clamp(dot(normal, lightDir), 0.0, 1.0);
    vec3 lightWeighting = (ka + kd * diffuseLightWeighting) * objectColor * lightColor
                        + ks * specularLightWeighting * lightColor;
    gl_FragColor = vec4(lightWeighting, 1.0);
}
