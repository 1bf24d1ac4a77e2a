// The sRGB encoding of [0, 1], the display image's (docs/rendering.md, "Display encoding"),
// shared by the composite and by the forward pass when it writes the display image itself
// (forward_output.glsl). Above the linear segment 1.055·x^(1/2.4) − 0.055 is fitted by
// x^(1/2), x^(1/4), x^(1/8) (three square roots), within 0.060/255 of the curve over
// (0.0031308, 1] (minimax by reweighted least squares), written about x = 1 so that white
// encodes to exactly 1 (each term is 0 there): lavapipe evaluates pow as exp2 · log2 per
// channel, which was a quarter of the composite's time, and a square root is one instruction.
vec3 srgb_encode(vec3 linear) {
    vec3 s1 = sqrt(linear), s2 = sqrt(s1), s3 = sqrt(s2);
    vec3 curve = 1.0 + 0.549449 * (s1 - 1.0) + 0.9154071 * (s2 - 1.0) - 0.5028039 * (s3 - 1.0);
    return mix(linear * 12.92, curve, greaterThan(linear, vec3(0.0031308)));
}
