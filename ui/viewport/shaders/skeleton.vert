#version 440
// Instanced solids (bones, joints, triads, markers): a unit mesh, per instance a
// model matrix (four columns) and a colour (alpha < 1 for the ghost).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 model0;
layout(location = 3) in vec4 model1;
layout(location = 4) in vec4 model2;
layout(location = 5) in vec4 model3;
layout(location = 6) in vec4 color;

layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec4 vColor;
layout(location = 2) out vec3 vWorld;

layout(std140, binding = 0) uniform Frame {
    mat4 viewProjection;   // clip-space correction included
    vec4 eye;              // world, metres
    vec4 lightDirection;   // world, towards the scene
};

out gl_PerVertex { vec4 gl_Position; };

void main()
{
    mat4 model = mat4(model0, model1, model2, model3);
    vec4 world = model * vec4(position, 1.0);
    // The model's columns are orthogonal (any scale): dividing by their squared
    // lengths gives the inverse transpose without inverse().
    vec3 scale2 = vec3(dot(model0.xyz, model0.xyz), dot(model1.xyz, model1.xyz), dot(model2.xyz, model2.xyz));
    vNormal = normalize(mat3(model) * (normal / scale2));
    vColor = color;
    vWorld = world.xyz;
    gl_Position = viewProjection * world;
}
