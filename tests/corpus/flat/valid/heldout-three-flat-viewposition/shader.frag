uniform vec3 uLightColor;
uniform vec3 uColor;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
uniform float uShininess;
varying vec3 vViewPosition;
varying vec3 vLightView;
void main() {
    // three.js FLAT_SHADED: normal = normalize( cross( dFdx( vViewPosition ), dFdy( vViewPosition ) ) )
    vec3 normal = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
    vec3 viewDir = normalize(vViewPosition);
    vec3 lightDir = normalize(vLightView + vViewPosition);
    vec3 halfDir = normalize(lightDir + viewDir);
    float dotNL = clamp(dot(normal, lightDir), 0.0, 1.0);
    float dotNH = clamp(dot(normal, halfDir), 0.0, 1.0);
    gl_FragColor = vec4((uAmbient + uDiffuse * dotNL) * uColor * uLightColor + uSpecular * pow(dotNH, uShininess) * uLightColor, 1.0);
}
