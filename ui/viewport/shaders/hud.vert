#version 440
// The HUD: one textured quad in pixels (origin top left), premultiplied image.
layout(location = 0) in vec4 vertex;   // x, y in pixels; u, v
layout(location = 0) out vec2 vUv;

layout(std140, binding = 0) uniform Hud {
    mat4 pixelToClip;   // clip-space correction included
};

out gl_PerVertex { vec4 gl_Position; };

void main()
{
    vUv = vertex.zw;
    gl_Position = pixelToClip * vec4(vertex.xy, 0.0, 1.0);
}
