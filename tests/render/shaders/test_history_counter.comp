#version 460
// Test kernel for the render graph's compute passes and history images: adds 1 to the
// one texel of a 1×1 storage image, so the value counts the frames since the last reset.
layout(local_size_x = 1) in;
layout(set = 0, binding = 0, r32f) uniform image2D counter;

void main() {
    imageStore(counter, ivec2(0), imageLoad(counter, ivec2(0)) + vec4(1.0));
}
