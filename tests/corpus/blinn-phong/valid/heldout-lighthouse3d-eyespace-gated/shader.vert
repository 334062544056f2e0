#version 300 es
uniform mat4 m_pvm;
uniform mat4 m_viewModel;
uniform mat4 m_view;
uniform mat3 m_normal;
uniform vec3 l_posWorld;

in vec4 position;
in vec3 normal;

out vec3 DataOut_normal;
out vec3 DataOut_eye;
out vec3 DataOut_lightDir;

void main () {
    vec4 pos = m_viewModel * position;
    vec4 l_pos = m_view * vec4(l_posWorld, 1.0);
    DataOut_normal = normalize(m_normal * normal);
    DataOut_lightDir = vec3(l_pos - pos);
    DataOut_eye = vec3(-pos);
    gl_Position = m_pvm * position;
}
