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
// A still pixel a moving instance passes over (velocity dilation, motion_tiles_pass.hpp):
// without motion of its own it gathers along the fastest nearby mover's (motion_neighbours),
// each sample taking the colour there only where a mover is visible in front of the pixel
// whose own trail reaches back to it, weighted by the share of the shutter the mover takes
// to cross the sample's stretch of the gather (reach / N / its trail), the rest the pixel's
// own: the trail behind a mover is drawn on the still world, and the mover's light is
// conserved (its leading edge thins by what the trail gains).
// Long exposures (kAccumulate, exposure > Δt): the digest's average of recent frames. The
// blurred texel is mixed with the previous frame's output (motion_history, bilinear over
// its valid texels) at the share `history_weight` = (T − Δt)/(T + Δt) (motion_blur_pass.hpp:
// the mean age of what the pixel shows is T/2, a box shutter's, at every frame rate), taken
// where this texel's point was a frame ago: the same screen place with head motion (a camera
// pan blurs everything), else the static world's place (a head turn moves nothing), and
// there only where a moving instance is now or the history carries its trail (a texel the
// previous frame marked): the still world is not averaged, so no head movement ghosts it.
// A texel the history visibly changed reports at least 1.5 px of blur, so the composite
// takes it over the sharp pixel.
#include "frame.glsl"
#include "tonemap.glsl"
#include "camera_blur.glsl"

layout(constant_id = 0) const uint kSamples = 8;
layout(constant_id = 1) const bool kHeadMotion = false;
layout(constant_id = 2) const bool kSourceHalf = false;  // hdr_color is the DoF's half-size image
layout(constant_id = 3) const bool kAccumulate = false;  // motion_history is bound (a long exposure)
layout(constant_id = 4) const int kMotionTile = 16;      // render pixels per motion_neighbours texel

layout(push_constant) uniform Params {
    uint eye_base;
    float shutter;  // exposure / Δt, at most 1; 0 on a first frame
    uint moved;     // 1: some instance moved since the previous frame
    float history_weight;  // (T − Δt)/(T + Δt) with a long exposure, else 0
    uvec2 render_extent;
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(set = 0, binding = 3) uniform sampler2DArray object_velocity;
// The previous frame's output (motion_history.frag): rgb; a = 0 none (after a reset), 1 kept,
// 2 kept and carrying a trail.
layout(set = 0, binding = 4) uniform sampler2DArray history;
// The fastest mover within a tile (motion_neighbours.frag): rg its motion in uv, a = 1 if any.
layout(set = 0, binding = 5) uniform sampler2DArray motion_neighbours;
layout(location = 0) out vec4 out_color;

// A moving surface's depth (half float) against the depth buffer's.
const float kSameSurface = 0.02;

vec2 static_world_motion(vec2 uv, float z, uint eye) {
    vec4 point = frame.eyes[eye].inverse_view_projection * vec4(uv * 2.0 - 1.0, z, 1.0);
    vec4 previous = frame.previous_view_projection[eye] * point;  // homogeneous: z = 0 is a direction
    if (previous.w <= 1e-6 * abs(point.w) + 1e-30) return vec2(0.0);  // behind the previous eye
    return 0.5 * ((uv * 2.0 - 1.0) - previous.xy / previous.w);
}

// The previous frame's output at `uv` of this eye: bilinear over the texels that hold one
// (rgb, a = the share of them that carry a trail); `valid`: the weight of those texels.
vec4 history_at(vec2 uv, uint eye, out float valid) {
    ivec2 half_last = (ivec2(params.render_extent) - 1) / 2;  // texel h's centre: render pixel edge 2h + 1
    vec2 t = uv * vec2(params.render_extent) * 0.5 - 0.5;
    ivec2 t0 = ivec2(floor(t));
    vec2 f = t - vec2(t0);
    vec3 sum = vec3(0.0);
    float trail = 0.0;
    valid = 0.0;
    for (int j = 0; j < 4; ++j) {
        ivec2 o = ivec2(j & 1, j >> 1);
        vec4 h = texelFetch(history, ivec3(clamp(t0 + o, ivec2(0), half_last), eye), 0);
        vec2 axis = mix(1.0 - f, f, vec2(o));
        float w = axis.x * axis.y * clamp(h.a, 0.0, 1.0);
        sum += w * h.rgb;
        trail += w * clamp(h.a - 1.0, 0.0, 1.0);
        valid += w;
    }
    return valid > 0.0 ? vec4(sum, trail) / valid : vec4(0.0);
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
    bool accumulating = kAccumulate && params.history_weight > 0.0;
    bool on_moving = false;  // a moving instance is the surface this texel sees
    float z = 0.0;
    if ((params.shutter > 0.0 && (kHeadMotion || params.moved != 0u)) || accumulating) {
        z = texelFetch(depth, ivec3(here, eye), 0).r;
        vec4 object = texelFetch(object_velocity, ivec3(here, eye), 0);
        on_moving = params.moved != 0u && object.a > 0.0 && abs(object.b - z) <= kSameSurface * max(object.b, z);
        vec2 motion = vec2(0.0);
        if (on_moving) {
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
    // No trail of its own (still, or under half a pixel): a nearby mover's trail may pass
    // over this pixel. (A pixel with its own trail keeps its own gather: with head motion a
    // turn blurs the still world, and a mover passing in front is not added to that.)
    vec2 passing = vec2(0.0);  // pixels
    if (samples == 0u && params.moved != 0u && params.shutter > 0.0) {
        vec4 mover = texelFetch(motion_neighbours, ivec3(here / kMotionTile, eye), 0);
        if (mover.a > 0.0) passing = clamp(mover.rg * params.shutter, vec2(-4.0), vec2(4.0)) * vec2(params.render_extent);
    }
    uint passing_samples = dot(passing, passing) >= 0.25 ? kSamples : 0u;
    float reach = length(passing);
    // Where the gather starts, in render pixels: the texel's centre along the motion, but
    // across it the representative pixel's, whose depth and motion the texel was judged by
    // (from the centre itself, a pixel off diagonally, a still texel above a mover's top
    // edge would gather along the mover's first row).
    vec2 along = reach > 0.0 ? passing / reach : vec2(0.0);
    vec2 passing_from = vec2(here) + 0.5 + dot(centre_at * source_px - vec2(here) - 0.5, along) * along;
    vec3 passed = vec3(0.0);  // Σ w·colour of the samples whose mover covered this pixel
    float passed_weight = 0.0;
    float passed_trail = 0.0;  // the longest trail that covers this pixel: its blur radius
    for (uint k = 0; k < passing_samples; ++k) {
        float a = (float(k) + 0.5) / float(kSamples);
        ivec2 y = clamp(ivec2(floor(passing_from + a * passing)), ivec2(0), last);
        vec4 object = texelFetch(object_velocity, ivec3(y, eye), 0);
        float z_y = texelFetch(depth, ivec3(y, eye), 0).r;
        float its_trail = length(clamp(object.rg * params.shutter, vec2(-4.0), vec2(4.0)) * vec2(params.render_extent));
        bool covers = object.a > 0.0 && abs(object.b - z_y) <= kSameSurface * max(object.b, z_y) && z_y >= z &&
                      its_trail >= a * reach;
        // The sample stands for reach/N pixels of the mover's path, which it crosses in
        // (reach/N)/its_trail of the shutter: a slower mover's samples weigh more.
        ivec2 p = kSourceHalf ? min(y / 2, source_last) : y;
        float w = covers ? reach / (float(kSamples) * max(its_trail, 0.5)) : 0.0;
        passed += w * sanitize_radiance(texelFetch(hdr_color, ivec3(p, eye), 0).rgb);
        passed_weight += w;
        passed_trail = covers ? max(passed_trail, its_trail) : passed_trail;
    }
    // A still pixel no trail covers stays sharp (radius 0): the composite keeps its own pixel.
    float radius = max(source_radius, samples > 0u ? length(trail) : passed_trail);
    vec3 colour = samples > 0u ? sum / float(samples) : centre;
    if (passed_weight > 0.0) {
        float scale = 1.0 / max(passed_weight, 1.0);  // the movers cover the pixel at most the whole shutter
        colour = passed * scale + (1.0 - passed_weight * scale) * centre;
    }
    if (accumulating) {
        vec2 uv = centre_at * source_px / vec2(params.render_extent);
        vec2 before = kHeadMotion ? uv : uv - static_world_motion(uv, z, eye);
        float valid = 0.0;
        vec4 previous = all(greaterThanEqual(before, vec2(0.0))) && all(lessThanEqual(before, vec2(1.0)))
                            ? history_at(before, eye, valid)
                            : vec4(0.0);
        float kept = kHeadMotion || on_moving ? 1.0 : previous.a;
        vec3 averaged = mix(colour, previous.rgb, params.history_weight * kept * valid);
        if (carries_trail(averaged, colour)) radius = max(radius, 1.5);
        colour = averaged;
    }
    out_color = vec4(colour, min(radius, kMaxRadiance));
}
