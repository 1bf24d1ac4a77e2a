// Shadow-map lookups of the forward shaders (docs/rendering.md, "Shadows").
layout(set = 0, binding = 5) uniform sampler2DArray shadow_map;    // one depth layer per cascade
layout(set = 0, binding = 6) uniform sampler2D spot_shadow_map;    // the shadowed spot light's map

// Which shadow maps the scene has, fixed when ForwardPass builds its pipelines: a scene
// without them gets a shader with no shadow code in it. A uniform branch is not enough on
// lavapipe: the untaken shadow lookups still cost ~40% of the default scene's forward pass
// (docs/performance.md, "Shader specialisation").
layout(constant_id = 0) const bool SCENE_HAS_CASCADES = true;
layout(constant_id = 1) const bool SCENE_HAS_SPOT_SHADOW = true;

// The square PCF kernel every map uses: (2r + 1)² nearest texels around the one holding uv,
// compared by hand, read 2×2 at a time by textureGather ((r + 1)² fetches, not (2r + 1)²; the
// same texels and the same result). Gather (gx, gy) is centred on the corner between texels
// k − r + 2g and k − r + 2g + 1 of each axis (k the texel holding uv), so it reads those two;
// in an axis's last gather the second one lies past the kernel and counts 0.
int pcf_taps(int radius) { return (2 * radius + 1) * (2 * radius + 1); }
// The first gather's corner, in texels: computed once per lookup, gather g at (corner + 2g) / size.
vec2 pcf_first_corner(vec2 uv, float size, int radius) { return floor(uv * size) - float(radius) + 1.0; }
// How many of gather (gx, gy)'s four depths hold `reference` lit; textureGather's order is
// (i0, j1), (i1, j1), (i1, j0), (i0, j0).
float pcf_gather_lit(vec4 stored, float reference, int radius, int gx, int gy) {
    float second_column = gx < radius ? 1.0 : 0.0, second_row = gy < radius ? 1.0 : 0.0;
    vec4 weights = vec4(second_row, second_column * second_row, second_column, 1.0);
    return dot(vec4(lessThanEqual(vec4(reference), stored)), weights);
}

// sin θ and tan θ (capped at 4) of the angle between normal and light: the normal offset
// grows with sin θ, the slope-scaled depth bias with 1 + tan θ.
vec2 shadow_slope(vec3 n, vec3 l) {
    float n_dot_l = clamp(dot(n, l), 0.0, 1.0);
    float sin_theta = sqrt(1.0 - n_dot_l * n_dot_l);
    return vec2(sin_theta, min(sin_theta / max(n_dot_l, 1e-3), 4.0));
}

// Fraction of the shadowed light reaching p through cascade c: normal offset and a
// slope-scaled depth bias (both in texels of the cascade) against acne, then the PCF
// kernel of nearest taps compared by hand (docs/rendering.md, "Shadows").
float cascade_visibility(int c, int set, vec3 p, vec3 n, vec3 l) {
    int layer = set * int(frame.shadows.params.x + 0.5) + c;
    float texel = frame.shadows.texel[set][c];
    vec2 slope = shadow_slope(n, l);
    vec3 offset_p = p + n * (frame.shadows.filtering.y * texel * slope.x);
    vec4 clip = frame.shadows.cascades[layer] * vec4(offset_p, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
    float bias = frame.shadows.filtering.x * texel * (1.0 + slope.y) * frame.shadows.depth_per_metre[set][c] +
                 kCascadeDepthQuantum;
    int radius = int(frame.shadows.filtering.z + 0.5);
    float size = frame.shadows.filtering.w, reference = ndc.z - bias;
    vec2 corner = pcf_first_corner(uv, size, radius);
    float lit = 0.0;
    for (int gy = 0; gy <= radius; ++gy)
        for (int gx = 0; gx <= radius; ++gx) {
            vec2 at = (corner + 2.0 * vec2(gx, gy)) / size;
            lit += pcf_gather_lit(textureGather(shadow_map, vec3(at, float(layer)), 0), reference, radius, gx, gy);
        }
    return lit / float(pcf_taps(radius));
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

// Fraction of the spot light reaching p through its perspective map. A texel's world size
// grows with the depth d along the light's axis (d · texel_per_metre), so normal offset and
// bias are scaled by it at p's depth; the bias is applied to the linear depth, then the
// reference goes back to the map's standard depth f·(1 − n/d)/(f − n) for the comparison.
float spot_visibility(vec3 p, vec3 n, vec3 l) {
    float near = frame.spot_shadow.position_near.w, far = frame.spot_shadow.direction_far.w;
    float depth = dot(p - frame.spot_shadow.position_near.xyz, frame.spot_shadow.direction_far.xyz);
    if (depth <= near) return 1.0;  // behind the light or nearer than its map starts
    float texel = depth * frame.spot_shadow.params.w;
    vec2 slope = shadow_slope(n, l);
    vec3 offset_p = p + n * (frame.spot_shadow.filtering.y * texel * slope.x);
    vec4 clip = frame.spot_shadow.view_projection * vec4(offset_p, 1.0);
    if (clip.w <= near) return 1.0;
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || clip.w > far) return 1.0;
    float biased = max(clip.w - frame.spot_shadow.filtering.x * texel * (1.0 + slope.y), near);
    float reference = far * (1.0 - near / biased) / (far - near);
    int radius = int(frame.spot_shadow.filtering.z + 0.5);
    float size = frame.spot_shadow.filtering.w;
    vec2 corner = pcf_first_corner(uv, size, radius);
    float lit = 0.0;
    for (int gy = 0; gy <= radius; ++gy)
        for (int gx = 0; gx <= radius; ++gx) {
            vec2 at = (corner + 2.0 * vec2(gx, gy)) / size;
            lit += pcf_gather_lit(textureGather(spot_shadow_map, at, 0), reference, radius, gx, gy);
        }
    return lit / float(pcf_taps(radius));
}

// How much of light i reaches p: 1 unshadowed; in full shadow 0 at strength 1, and
// 1 − strength below that (a shadowed light may only be darkened, algorithms digest 2.2).
float light_shadow(uint i, vec3 p, vec3 n, vec3 l) {
    if (SCENE_HAS_CASCADES && frame.shadows.params.x > 0.5 && i == uint(frame.shadows.params.y + 0.5))
        return mix(1.0, shadow_visibility(p, n, l), frame.shadows.params.z);
    if (SCENE_HAS_SPOT_SHADOW && frame.spot_shadow.params.x > 0.5 && i == uint(frame.spot_shadow.params.y + 0.5))
        return mix(1.0, spot_visibility(p, n, l), frame.spot_shadow.params.z);
    return 1.0;
}
