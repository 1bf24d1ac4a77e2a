#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Depth of field (section 4.3 of the algorithms digest; render/passes/dof_pass.hpp). Thin
// lens with the projective depth Z = a + b/z of the reverse-Z, infinite-far projection
// (a = 0, b = the near plane): the blur radius is r = |Z − P'|·S with P' = b/P (P the
// focus distance) and S = D·d/(2b) (D the aperture, d = 1: the eye's tangent plane), so
// r is in tangent units (≈ radians near the axis) and becomes pixels only through this
// eye's projection: the blur has one visual angle at every render scale and on every
// headset. At the focus plane Z = P' and r = 0 exactly: every sample is the pixel itself.
// Gather with a Gaussian of σ = r, importance-sampled: not separable (σ varies per
// pixel), so N equal-weight samples at the 2-D Gaussian's inverse CDF — radius
// σ·√(−2 ln(1 − u)) (Rayleigh), u = (k + ½)/N, at golden-angle steps around the pixel —
// each read at its nearest texel (texelFetch: never outside this eye's rendered part,
// and an upstream NaN stays in its own sample, where sanitize_radiance removes it).
// A sample whose screen depth differs from the centre's by more than a fraction of the
// larger is rejected, so a sharp foreground does not bleed into a blurred background or
// the reverse; the accepted ones are averaged (the centre if none is).
// At half the render size per axis (¼ of the pixels): texel h gathers around its centre,
// render pixel edge 2h + 1, with the depth of its representative pixel 2h (camera_blur.glsl:
// the composite's depth-aware upsampling compares against that pixel), and keeps in alpha
// the blur radius in render pixels, by which the composite chooses between this image and
// the sharp render pixel.
#include "frame.glsl"
#include "tonemap.glsl"
#include "camera_blur.glsl"

layout(constant_id = 0) const uint kSamples = 16;

layout(push_constant) uniform Params {
    uint eye_base;
    float focus_m;          // P, 0.01 … 1e4 m
    float aperture_m;       // D
    float reject_fraction;  // render/passes/dof_pass.hpp kDofRejectFraction
    uvec2 render_extent;    // the rendered part of the full-size render images
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(location = 0) out vec4 out_color;

const float kGoldenAngle = 2.39996323;

bool same_surface(float z_sample, float z_centre) {
    return abs(z_sample - z_centre) <= params.reject_fraction * max(z_sample, z_centre);
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 last = ivec2(params.render_extent) - 1;
    ivec2 here = camera_blur_pixel(ivec2(gl_FragCoord.xy), last);
    vec2 centre_at = 2.0 * floor(gl_FragCoord.xy) + 1.0;  // the texel's centre in render pixels
    float z_centre = texelFetch(depth, ivec3(here, eye), 0).r;
    vec3 centre = sanitize_radiance(texelFetch(hdr_color, ivec3(here, eye), 0).rgb);

    float b = frame.eyes[eye].projection[3][2];     // Z = a + b/z, a = 0
    float focus_depth = b / params.focus_m;          // P'
    float coc_scale = params.aperture_m / (2.0 * b); // S = D·d/(2b), d = 1
    float r = abs(z_centre - focus_depth) * coc_scale;
    vec4 t = frame.eyes[eye].tan_fov;  // left, right, up, down
    vec2 span = vec2(abs(t.y - t.x), abs(t.z - t.w));
    vec2 pixels_per_tangent = vec2(params.render_extent) / span;
    // A σ larger than the image spreads no further: keeps the offsets finite and meaningful.
    float sigma = min(r, max(span.x, span.y));
    // Every sample lies within the last one's radius; below half a pixel all of them read
    // the centre texel, so the loop would return the centre exactly: skip it (a loop to a
    // per-pixel count, not an early return: lavapipe runs a returned pixel's fetches
    // masked, but leaves a loop once no pixel of the block is still in it).
    float farthest = sigma * sqrt(-2.0 * log(0.5 / float(kSamples)));
    float radius_px = sigma * max(pixels_per_tangent.x, pixels_per_tangent.y);
    uint samples = farthest * max(pixels_per_tangent.x, pixels_per_tangent.y) < 0.5 ? 0u : kSamples;
    vec3 sum = vec3(0.0);
    float accepted = 0.0;
    // The golden-angle step as a rotation: no trigonometry per sample (it was most of the cost).
    const mat2 kStep = mat2(cos(kGoldenAngle), sin(kGoldenAngle), -sin(kGoldenAngle), cos(kGoldenAngle));
    vec2 direction = vec2(1.0, 0.0);
    vec2 scale = sigma * pixels_per_tangent;
    for (uint k = 0; k < samples; ++k, direction = kStep * direction) {
        float u = (float(k) + 0.5) / float(kSamples);
        vec2 offset = sqrt(-2.0 * log(1.0 - u)) * direction * scale;
        ivec2 p = clamp(ivec2(floor(centre_at + offset)), ivec2(0), last);
        if (!same_surface(texelFetch(depth, ivec3(p, eye), 0).r, z_centre)) continue;
        sum += sanitize_radiance(texelFetch(hdr_color, ivec3(p, eye), 0).rgb);
        accepted += 1.0;
    }
    out_color = vec4(accepted > 0.0 ? sum / accepted : centre, min(radius_px, kMaxRadiance));
}
