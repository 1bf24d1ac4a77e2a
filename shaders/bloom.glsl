// Section 4.2 of the algorithms digest: what the bloom passes share.
// The bloom images are ¼ of the render size per axis (1/16 of its pixels); texel t of a
// bloom image covers render pixels 4t … 4t+3.
const uint kBloomDivisor = 4;
// The largest half float: the RGBA16F glare never overflows to Inf (a huge strength).
const float kMaxGlare = 65504.0;

uvec2 bloom_extent(uvec2 render_extent) { return (render_extent + kBloomDivisor - 1) / kBloomDivisor; }

// The Gaussian's σ in bloom texels along one axis of one eye: σ in degrees at the optical
// axis, where a tangent-plane image has `pixels / (tan_hi − tan_lo)` pixels per radian. So a
// blur of fixed visual angle at every render scale and on every headset.
float sigma_texels(float sigma_deg, float tan_lo, float tan_hi, uint bloom_texels) {
    return radians(sigma_deg) * float(bloom_texels) / abs(tan_hi - tan_lo);
}

// erf⁻¹ (M. Giles, "Approximating the erfinv function", single precision). The inverse of
// the Gaussian's CDF is then Φ⁻¹(p) = √2 · erf⁻¹(2p − 1).
float erfinv(float x) {
    float w = -log((1.0 - x) * (1.0 + x));
    float p;
    if (w < 5.0) {
        w -= 2.5;
        p = 2.81022636e-08;
        p = 3.43273939e-07 + p * w;
        p = -3.5233877e-06 + p * w;
        p = -4.39150654e-06 + p * w;
        p = 0.00021858087 + p * w;
        p = -0.00125372503 + p * w;
        p = -0.00417768164 + p * w;
        p = 0.246640727 + p * w;
        p = 1.50140941 + p * w;
    } else {
        w = sqrt(w) - 3.0;
        p = -0.000200214257;
        p = 0.000100950558 + p * w;
        p = 0.00134934322 + p * w;
        p = -0.00367342844 + p * w;
        p = 0.00573950773 + p * w;
        p = -0.0076224613 + p * w;
        p = 0.00943887047 + p * w;
        p = 1.00167406 + p * w;
        p = 2.83297682 + p * w;
    }
    return p * x;
}
