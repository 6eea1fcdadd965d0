#version 440
layout(location = 0) in vec4 vColor;
layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = vec4(vColor.rgb * vColor.a, vColor.a);   // premultiplied alpha
}
