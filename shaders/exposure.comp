#version 460
#extension GL_GOOGLE_include_directive : require
// The meter's reduction and the eye's adaptation, once per frame for both eyes together
// (one workgroup): Y'_now = exp(Σ w·log(δ + Y) / Σ w) over both layers of the ¼-size
// log-luminance image, then Y'_t = Y'_{t−1} + (Y'_now − Y'_{t−1})(1 − exp(−Δt/τ)), τ by
// direction. The 1×1 history image holds x = Y'_now, y = Y'_t; it reads 0 after a reset
// (first frame, time jump), and then the eye adapts at once.
#include "tonemap.glsl"

layout(local_size_x = 256) in;
layout(set = 0, binding = 0) uniform sampler2DArray log_luminance;  // xy: Σ w·log(δ + Y), Σ w
layout(set = 0, binding = 1, rgba32f) uniform image2D exposure;

layout(push_constant) uniform Params {
    uvec2 extent;          // the rendered part of log_luminance
    float dt_s;            // display time since the last frame (0: the same instant)
    float tau_brighter_s;  // τ dark -> bright
    float tau_darker_s;    // τ bright -> dark
    float clip_low;        // percentile clipping as fractions of the metered weight;
    float clip_high;       // [0, 1] meters everything
} params;

const uint kThreads = 256;
const uint kBins = 128;
// Histogram range of log(δ + Y): from δ to the largest half float.
const float kLogMin = log(kLogDelta);
const float kLogMax = log(kMaxRadiance) + 1.7;  // Y_xyz of white at kMaxRadiance

shared float partial_sum[kThreads];
shared float partial_weight[kThreads];
shared uint histogram[kBins];
shared float log_range[2];

uint bin_of(float log_y) {
    return uint(clamp((log_y - kLogMin) / (kLogMax - kLogMin) * float(kBins), 0.0, float(kBins - 1)));
}

// The [low, high] range of log luminance that percentile clipping keeps (histogram of the
// 4×4 blocks' mean log luminance, weighted; bin edges).
void clip_range(uint texels) {
    for (uint b = gl_LocalInvocationIndex; b < kBins; b += kThreads) histogram[b] = 0u;
    barrier();
    for (uint i = gl_LocalInvocationIndex; i < texels; i += kThreads) {
        uint layer = i / (params.extent.x * params.extent.y), rest = i % (params.extent.x * params.extent.y);
        vec2 lw = texelFetch(log_luminance, ivec3(rest % params.extent.x, rest / params.extent.x, layer), 0).xy;
        if (lw.y > 0.0) atomicAdd(histogram[bin_of(lw.x / lw.y)], uint(lw.y * 16.0 + 0.5));
    }
    barrier();
    if (gl_LocalInvocationIndex == 0) {
        uint total = 0u;
        for (uint b = 0u; b < kBins; ++b) total += histogram[b];
        uint below = 0u, low = 0u, high = kBins - 1u;
        bool found_low = false;
        for (uint b = 0u; b < kBins; ++b) {
            if (!found_low && float(below + histogram[b]) > params.clip_low * float(total)) { low = b; found_low = true; }
            below += histogram[b];
            if (float(below) >= params.clip_high * float(total)) { high = b; break; }
        }
        float bin_width = (kLogMax - kLogMin) / float(kBins);
        log_range[0] = kLogMin + float(low) * bin_width;
        log_range[1] = kLogMin + float(high + 1u) * bin_width;
    }
    barrier();
}

void main() {
    uint texels = params.extent.x * params.extent.y * 2u;
    bool clipping = params.clip_low > 0.0 || params.clip_high < 1.0;
    if (clipping) clip_range(texels);
    float sum = 0.0, weight = 0.0;
    for (uint i = gl_LocalInvocationIndex; i < texels; i += kThreads) {
        uint layer = i / (params.extent.x * params.extent.y), rest = i % (params.extent.x * params.extent.y);
        vec2 lw = texelFetch(log_luminance, ivec3(rest % params.extent.x, rest / params.extent.x, layer), 0).xy;
        if (clipping && (lw.y <= 0.0 || lw.x / lw.y < log_range[0] || lw.x / lw.y > log_range[1])) continue;
        sum += lw.x;
        weight += lw.y;
    }
    partial_sum[gl_LocalInvocationIndex] = sum;
    partial_weight[gl_LocalInvocationIndex] = weight;
    barrier();
    for (uint stride = kThreads / 2u; stride > 0u; stride /= 2u) {
        if (gl_LocalInvocationIndex < stride) {
            partial_sum[gl_LocalInvocationIndex] += partial_sum[gl_LocalInvocationIndex + stride];
            partial_weight[gl_LocalInvocationIndex] += partial_weight[gl_LocalInvocationIndex + stride];
        }
        barrier();
    }
    if (gl_LocalInvocationIndex != 0u) return;
    float now = partial_weight[0] > 0.0 ? exp(partial_sum[0] / partial_weight[0]) : kLogDelta;
    float previous = imageLoad(exposure, ivec2(0)).y;
    float adapted;
    if (!(previous > 0.0)) {
        adapted = now;  // first frame, or after a time jump: adapt at once
    } else if (params.dt_s <= 0.0) {
        adapted = previous;  // Δt = 0 changes nothing
    } else {
        float tau = now > previous ? params.tau_brighter_s : params.tau_darker_s;
        float rate = tau > 0.0 ? 1.0 - exp(-params.dt_s / tau) : 1.0;
        adapted = previous + (now - previous) * rate;
    }
    imageStore(exposure, ivec2(0), vec4(now, adapted, 0.0, 0.0));
}
