#version 300 es
in vec3 vertexPosition;
in vec3 vertexNormal;
uniform mat4 mMatrix;
uniform mat4 vMatrix;
uniform mat4 pMatrix;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec3 objectColor;
uniform float ka, kd, ks, shininess;
out vec3 vColor;

float powSafe(float x, float e) {
    // pow written as exp2(e*log2(x)); x == 0 handled so that 0^e = 0 for e > 0
    return x > 0.0 ? exp2(e * log2(x)) : 0.0;
}

void main() {
    vec3 p = (mMatrix * vec4(vertexPosition, 1.0)).xyz;
    // the view matrix is rigid: eye = -R^T t
    mat3 R = mat3(vMatrix);
    vec3 eye = -(transpose(R) * vMatrix[3].xyz);
    mat3 nm = transpose(inverse(mat3(mMatrix)));
    vec3 n = normalize(nm * vertexNormal);
    vec3 l = normalize(lightPosition - p);
    vec3 v = normalize(eye - p);
    float nl = dot(n, l);
    vec3 r = normalize(2.0 * nl * n - l);
    float rv = dot(r, v);
    float Id = kd * clamp(nl, 0.0, 1.0);
    float Is = ks * powSafe(clamp(rv, 0.0, 1.0), shininess);
    vColor = (ka + Id) * objectColor * lightColor + Is * lightColor;
    gl_Position = pMatrix * vMatrix * vec4(p, 1.0);
}
