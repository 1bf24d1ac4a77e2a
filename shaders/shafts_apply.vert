#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The light shafts' merge's quad (shaders/fullscreen.vert's two triangles), plus what the
// fragments would otherwise compute from the frame uniforms per pixel (shafts_apply.frag):
// the vector from the eye to the pixel's point on the near plane, which is linear across the
// screen (the inverse view-projection's w is the same for every point of the near plane:
// it depends on depth only), so interpolating it from the corners is exact; and, flat, what
// is the same for every pixel: the near-plane depth b, the sunlight's direction and its
// σ_s-weighted irradiance, and the lit-transmittance image's texel size. lavapipe loads a uniform indexed by the eye once per pixel (the
// inverse view-projection alone was 16 of them); a varying is interpolated, a flat one
// broadcast.
#include "frame.glsl"

layout(constant_id = 1) const bool kInset = false;

// Mirrors shafts_apply.frag's Params.
layout(push_constant) uniform Params {
    uint eye_base;
    float sigma_t;
    float sigma_s;
    float g;
    float far_m;
    float same_fraction;
    uint light;
    uint pad;
    uvec2 render_extent;
    uvec2 extent;
    uvec2 inset_extent;
    uvec2 pad2;
    vec4 field_from_inset[2];
} params;

layout(set = 0, binding = 2) uniform usampler2DArray lit_transmittance;  // only its size is read here

layout(location = 0) in vec2 in_corner;
layout(location = 0) out vec3 out_to_near;          // eye → this pixel's near-plane point, world metres
layout(location = 1) flat out float out_near_depth;  // b: the view depth of reverse-Z 1
layout(location = 2) flat out vec3 out_light_travel; // unit: the direction the sunlight travels
layout(location = 3) flat out vec3 out_scattering;   // σ_s · E (RGB)
layout(location = 4) flat out vec2 out_lit_texel_scale;  // 1 / the lit-transmittance image's size (its gathers)

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    gl_Position = vec4(in_corner * 2.0 - 1.0, 0.0, 1.0);
    // The corner's place in the field's render pixels over their extent (the inset's pixels
    // lie in the field by its uv map; shafts.glsl view_ray_at does the same per pixel).
    vec2 field_uv = kInset ? in_corner * params.field_from_inset[eye].xy + params.field_from_inset[eye].zw : in_corner;
    out_to_near = eye_to_near_plane(eye, field_uv * 2.0 - 1.0);
    out_near_depth = frame.eyes[eye].projection[3][2];
    Light sun = frame.lights[params.light];
    out_light_travel = normalize(sun.direction_range.xyz);
    out_scattering = params.sigma_s * sun.color_intensity.rgb * sun.color_intensity.w;
    out_lit_texel_scale = 1.0 / vec2(textureSize(lit_transmittance, 0).xy);
}
