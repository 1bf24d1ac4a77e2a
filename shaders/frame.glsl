// Per-frame data shared by every pass; mirrors render/frame_uniforms.hpp (std140).
struct Eye {
    mat4 view;
    mat4 projection;
    mat4 view_projection;
    mat4 inverse_view_projection;
    vec4 position;
    vec4 tan_fov;  // left, right, up, down
};

struct Light {
    vec4 position_type;
    vec4 direction_range;
    vec4 color_intensity;
    vec4 cone;
};

struct Shadows {
    mat4 cascades[8];  // [set * count + cascade]: world -> light clip; standard depth, uv = xy * 0.5 + 0.5
    vec4 split_far;    // view depth where each cascade ends
    vec4 texel[2];     // per set: world size of a texel per cascade
    vec4 depth_per_metre[2];  // per set: light-clip depth units per metre along the light, per cascade
    vec4 sets;         // x: 1 shared by both eyes, 2 one set per eye (comparison only)
    vec4 params;       // x cascade count (0: none), y shadowed light index, z strength, w blend band
    vec4 filtering;       // x depth bias (texels), y normal offset (texels), z PCF radius (texels), w resolution
};

// One step of the cascades' 16-bit depth (render/passes/shadow_casters.hpp
// kCascadeShadowFormat), added to every cascade comparison's bias: the stored depth is
// rounded to the nearest step, so a surface can read its own depth up to ½ step nearer than
// it is, which the texel-scaled bias alone does not cover where a cascade's texels are small
// against its depth range (2r + the caster distance) or the scene's depth_bias is 0.
const float kCascadeDepthQuantum = 1.0 / 65535.0;

struct SpotShadow {
    mat4 view_projection;  // world -> light clip; standard depth, uv = xy * 0.5 + 0.5
    vec4 position_near;    // xyz light position, w near plane (m along the axis)
    vec4 direction_far;    // xyz unit axis, w far plane
    vec4 params;           // x 1 = on (0: none), y shadowed light index, z strength, w texel size per metre of depth
    vec4 filtering;        // x depth bias (texels), y normal offset (texels), z PCF radius (texels), w resolution
};

const uint MAX_LIGHTS = 8;
const float PI = 3.14159265358979;

layout(set = 0, binding = 0, std140) uniform Frame {
    Eye eyes[2];
    vec4 ambient;
    vec4 background;
    vec4 environment;
    vec4 sun_direction;
    vec4 render_scale;
    vec4 distortion;
    vec4 chroma;
    mat4 timewarp[2];
    uvec4 counts;
    Light lights[MAX_LIGHTS];
    Shadows shadows;
    SpotShadow spot_shadow;
    mat4 previous_view_projection[2];  // one frame earlier (this frame's own on a first frame)
} frame;

// The vector from eye `eye` to the point of its near plane at `ndc`. Affine in ndc (the
// inverse view-projection's w is the same over the near plane), so a vertex shader may
// hand it to fragments interpolated or as affine coefficients (shafts_apply.vert, ao.vert).
vec3 eye_to_near_plane(uint eye, vec2 ndc) {
    vec4 near_h = frame.eyes[eye].inverse_view_projection * vec4(ndc, 1.0, 1.0);
    return near_h.xyz / near_h.w - frame.eyes[eye].position.xyz;
}
