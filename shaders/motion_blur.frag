#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Motion blur (section 4.4 of the algorithms digest; render/passes/motion_blur_pass.hpp):
// the filter oriented along the pixel's own motion. The motion over the frame, in uv units:
// - a moving instance's (object_velocity, from its previous and current transform) where
//   that instance is the surface this pixel sees (its depth matches the depth buffer's);
// - else, with head motion, the static world's: the pixel's point (depth, inverse
//   view-projection) projected by the previous frame's view-projection; without head
//   motion the static world does not move (exactly 0: no head movement ever blurs).
// The shutter is open for the last `shutter` of the frame interval; a time a before the end
// of it, pixel x saw what is now at x + motion·a/Δt (it has moved on since), so the pixel
// averages N samples of this image from x towards x + motion × shutter, each at its nearest texel
// (texelFetch: inside this eye's rendered part, and a NaN stays in its own sample, where
// sanitize_radiance removes it). Under half a pixel of trail the pixel is left as it is.
// At half the render size per axis (camera_blur.glsl): texel h blurs along the motion of
// its representative render pixel 2h, from the texel's centre (render pixel edge 2h + 1),
// reading the render-size image or, after depth of field, the half-size one (kSourceHalf);
// its alpha, the blur radius the composite blends by, is the larger of the trail's length
// and the source's radius.
#include "frame.glsl"
#include "tonemap.glsl"
#include "camera_blur.glsl"

layout(constant_id = 0) const uint kSamples = 8;
layout(constant_id = 1) const bool kHeadMotion = false;
layout(constant_id = 2) const bool kSourceHalf = false;  // hdr_color is the DoF's half-size image

layout(push_constant) uniform Params {
    uint eye_base;
    float shutter;  // exposure / Δt, at most 1; 0 on a first frame
    uint moved;     // 1: some instance moved since the previous frame
    uint pad;
    uvec2 render_extent;
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(set = 0, binding = 3) uniform sampler2DArray object_velocity;
layout(location = 0) out vec4 out_color;

// A moving surface's depth (half float) against the depth buffer's.
const float kSameSurface = 0.02;

vec2 static_world_motion(vec2 uv, float z, uint eye) {
    vec4 point = frame.eyes[eye].inverse_view_projection * vec4(uv * 2.0 - 1.0, z, 1.0);
    vec4 previous = frame.previous_view_projection[eye] * point;  // homogeneous: z = 0 is a direction
    if (previous.w <= 1e-6 * abs(point.w) + 1e-30) return vec2(0.0);  // behind the previous eye
    return 0.5 * ((uv * 2.0 - 1.0) - previous.xy / previous.w);
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 texel = ivec2(gl_FragCoord.xy);
    ivec2 last = ivec2(params.render_extent) - 1;
    ivec2 here = camera_blur_pixel(texel, last);
    // The source's texel size in render pixels, its last texel, and this texel's centre in it.
    float source_px = kSourceHalf ? 2.0 : 1.0;
    ivec2 source_last = kSourceHalf ? last / 2 : last;
    vec2 centre_at = kSourceHalf ? vec2(texel) + 0.5 : 2.0 * vec2(texel) + 1.0;
    vec4 source_centre = texelFetch(hdr_color, ivec3(kSourceHalf ? texel : here, eye), 0);
    vec3 centre = sanitize_radiance(source_centre.rgb);
    float source_radius = kSourceHalf ? source_centre.a : 0.0;
    // Nothing can have moved (no time passed, or a still scene without head motion): the
    // image as it is, without reading depth and velocity. Loops run to a per-pixel count
    // instead of returning early: lavapipe runs a returned pixel's remaining fetches
    // masked, but leaves a loop once no pixel of the block is still in it.
    vec2 trail = vec2(0.0);  // pixels
    if (params.shutter > 0.0 && (kHeadMotion || params.moved != 0u)) {
        float z = texelFetch(depth, ivec3(here, eye), 0).r;
        vec4 object = texelFetch(object_velocity, ivec3(here, eye), 0);
        vec2 motion = vec2(0.0);
        if (object.a > 0.0 && abs(object.b - z) <= kSameSurface * max(object.b, z)) {
            motion = object.rg;
        } else if (kHeadMotion) {
            motion = static_world_motion((vec2(here) + 0.5) / vec2(params.render_extent), z, eye);
        }
        trail = clamp(motion * params.shutter, vec2(-4.0), vec2(4.0)) * vec2(params.render_extent);
    }
    uint samples = dot(trail, trail) >= 0.25 ? kSamples : 0u;  // also 0 for a NaN motion
    vec3 sum = vec3(0.0);
    for (uint k = 0; k < samples; ++k) {
        float a = (float(k) + 0.5) / float(kSamples);
        ivec2 p = clamp(ivec2(floor(centre_at + a * trail / source_px)), ivec2(0), source_last);
        sum += sanitize_radiance(texelFetch(hdr_color, ivec3(p, eye), 0).rgb);
    }
    float radius = max(source_radius, samples > 0u ? length(trail) : 0.0);
    out_color = vec4(samples > 0u ? sum / float(samples) : centre, min(radius, kMaxRadiance));
}
