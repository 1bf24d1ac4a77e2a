// Depth of field and motion blur at half the render size per axis (¼ of the pixels;
// docs/rendering.md, "Depth of field and motion blur"): what the half-size gathers
// (dof.frag, motion_blur.frag) and the composite's upsampling agree on. A half-size texel h
// covers render pixels 2h … 2h + 1; its representative pixel, whose depth (and velocity)
// it was gathered for, is 2h; its alpha is the blur radius in render pixels.

ivec2 camera_blur_pixel(ivec2 texel, ivec2 last_pixel) { return min(2 * texel, last_pixel); }

// Screen depths (reverse Z) of one surface: within a fraction of the larger
// (render/passes/dof_pass.hpp kDofRejectFraction; the digest's "depth differs strongly").
const float kCameraBlurSameSurface = 0.2;

bool same_depth(float z_a, float z_b, float fraction) { return abs(z_a - z_b) <= fraction * max(z_a, z_b); }

// Motion blur's long exposure (motion_blur.frag, motion_history.frag): whether the average of
// recent frames visibly differs from this frame's texel (1/256 of the brighter, per channel):
// such a texel carries a trail the next frame keeps averaging, even on the still world.
bool carries_trail(vec3 averaged, vec3 now) {
    vec3 larger = max(averaged, now);
    float scale = max(larger.r, max(larger.g, larger.b));
    return any(greaterThan(abs(averaged - now), vec3(scale / 256.0)));
}
