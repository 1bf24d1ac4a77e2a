// Shadow-map lookups of the forward shaders (docs/rendering.md, "Shadows").
layout(set = 0, binding = 5) uniform sampler2DArray shadow_map;    // one depth layer per cascade

// Fraction of the shadowed light reaching p through cascade c: normal offset and a
// slope-scaled depth bias (both in texels of the cascade) against acne, then a square PCF
// kernel of nearest taps compared by hand (docs/rendering.md, "Shadows").
float cascade_visibility(int c, int set, vec3 p, vec3 n, vec3 l) {
    int layer = set * int(frame.shadows.params.x + 0.5) + c;
    float texel = frame.shadows.texel[set][c];
    float n_dot_l = clamp(dot(n, l), 0.0, 1.0);
    float sin_theta = sqrt(1.0 - n_dot_l * n_dot_l);
    vec3 offset_p = p + n * (frame.shadows.filtering.y * texel * sin_theta);
    vec4 clip = frame.shadows.cascades[layer] * vec4(offset_p, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
    float tan_theta = min(sin_theta / max(n_dot_l, 1e-3), 4.0);
    float bias = frame.shadows.filtering.x * texel * (1.0 + tan_theta) * frame.shadows.depth_per_metre[set][c];
    int radius = int(frame.shadows.filtering.z + 0.5);
    vec2 step = vec2(1.0 / frame.shadows.filtering.w);
    float lit = 0.0;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            float stored = textureLod(shadow_map, vec3(uv + vec2(dx, dy) * step, float(layer)), 0.0).r;
            lit += ndc.z - bias <= stored ? 1.0 : 0.0;
        }
    float taps = float((2 * radius + 1) * (2 * radius + 1));
    return lit / taps;
}

// The cascade is picked by view depth along the head's forward axis, which both eyes share
// (their views differ by a sideways offset only), so a point gets the same cascade — and
// the same shadow — in both eyes. Across the last `band` of a cascade's range the result
// blends into the next cascade (the last one fades to unshadowed).
float shadow_visibility(vec3 p, vec3 n, vec3 l) {
    int count = int(frame.shadows.params.x + 0.5);
    int set = frame.shadows.sets.x > 1.5 ? int(gl_ViewIndex + draw.eye_base) : 0;
    float depth = -(frame.eyes[0].view * vec4(p, 1.0)).z;
    for (int c = 0; c < count; ++c) {
        float far_c = frame.shadows.split_far[c];
        if (depth > far_c) continue;
        float near_c = c == 0 ? 0.0 : frame.shadows.split_far[c - 1];
        float band = frame.shadows.params.w * (far_c - near_c);
        float v = cascade_visibility(c, set, p, n, l);
        float t = band > 0.0 ? clamp((depth - (far_c - band)) / band, 0.0, 1.0) : 0.0;
        if (t > 0.0) v = mix(v, c + 1 < count ? cascade_visibility(c + 1, set, p, n, l) : 1.0, t);
        return v;
    }
    return 1.0;
}

