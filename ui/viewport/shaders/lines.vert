#version 440
// The floor grid and other world-space lines: position and colour per vertex.
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 vColor;

layout(std140, binding = 0) uniform Frame {
    mat4 viewProjection;
    vec4 eye;
    vec4 lightDirection;
};

out gl_PerVertex { vec4 gl_Position; };

void main()
{
    vColor = color;
    gl_Position = viewProjection * vec4(position, 1.0);
}
