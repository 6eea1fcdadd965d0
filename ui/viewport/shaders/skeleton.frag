#version 440
// Key light, a head-on fill and a small highlight, so round and flat parts read.
layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec4 vColor;
layout(location = 2) in vec3 vWorld;

layout(location = 0) out vec4 fragColor;

layout(std140, binding = 0) uniform Frame {
    mat4 viewProjection;
    vec4 eye;
    vec4 lightDirection;
};

void main()
{
    vec3 n = normalize(vNormal);
    vec3 toEye = normalize(eye.xyz - vWorld);
    if (dot(n, toEye) < 0.0)
        n = -n;   // inside of an open mesh
    vec3 toLight = normalize(-lightDirection.xyz);
    float key = max(dot(n, toLight), 0.0);
    float fill = max(dot(n, toEye), 0.0);
    float highlight = pow(max(dot(n, normalize(toLight + toEye)), 0.0), 40.0) * 0.2;
    vec3 shaded = vColor.rgb * (0.22 + 0.58 * key + 0.25 * fill) + vec3(highlight);
    fragColor = vec4(shaded * vColor.a, vColor.a);   // premultiplied alpha
}
