#version 460
// The motion of this surface point over the frame in uv units (ndc / 2), its screen depth
// and a coverage of 1 (render/passes/velocity_pass.hpp). Interpolated clip positions
// are divided here, per pixel: a perspective-correct position at both times.
layout(location = 0) in vec4 in_current_clip;
layout(location = 1) in vec4 in_previous_clip;
layout(location = 0) out vec4 out_velocity;

void main() {
    vec2 current = in_current_clip.xy / in_current_clip.w;
    // A previous position behind the eye (w ≤ 0) has no image position: no motion known.
    vec2 motion = in_previous_clip.w > 1e-6 ? 0.5 * (current - in_previous_clip.xy / in_previous_clip.w) : vec2(0.0);
    // Four image widths per frame is beyond any blur, and keeps the half floats finite.
    out_velocity = vec4(clamp(motion, vec2(-4.0), vec2(4.0)), gl_FragCoord.z, 1.0);
}
