// Section 4.1 of the algorithms digest, shared by the luminance meter and the composite.
// The digest's RGB -> XYZ matrix row for Y, normalised by 1/0.176 as the digest writes it:
// the metered (geometric-mean) luminance and the report use this Y.
const vec3 kLuminanceRow = vec3(0.176, 0.812, 0.010);
const float kXyzNormalisation = 1.0 / 0.176;
// δ of Y' = exp(mean(log(δ + Y))): keeps log finite at black pixels and is far below any
// luminance the meter must resolve (1e-9 still meters within 0.1 %).
const float kLogDelta = 1e-12;
// Upstream NaN reads as black and ±Inf as the largest half float, so the chain stays finite.
const float kMaxRadiance = 65504.0;

vec3 sanitize_radiance(vec3 rgb) {
    rgb = mix(rgb, vec3(0.0), isnan(rgb));
    return clamp(rgb, vec3(0.0), vec3(kMaxRadiance));
}

float xyz_luminance(vec3 rgb) { return kXyzNormalisation * dot(rgb, kLuminanceRow); }

// [r g b] = [R G B] · D / Y with Y the un-normalised 0.176 R + 0.812 G + 0.010 B and
// D = Y_r (1 + Y_r / Y_w²) / (1 + Y_r), Y_r = α Y_xyz / Y'. With q = α / (0.176 Y')
// (tone_map_factor), Y_r = q · Y and D / Y = q · (1 + Y_r / Y_w²) / (1 + Y_r): no division by
// a black pixel's Y, and q and 1 / Y_w² are the same for every pixel (composite.vert hands
// them on, so a pixel pays one division).
float tone_map_factor(float adapted, float key) { return key * kXyzNormalisation / adapted; }

vec3 tone_map(vec3 rgb, float q, float inv_white_sq) {
    float relative = q * dot(rgb, kLuminanceRow);
    return rgb * (q * (1.0 + relative * inv_white_sq) / (1.0 + relative));
}
