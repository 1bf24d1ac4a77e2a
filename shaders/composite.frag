#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The chain's one full-resolution pass: tone mapping (when the scene asks; section 4.1 of
// the digest, the adapted luminance from the exposure pass, the same for both eyes) and
// the display encoding, into an 8-bit sRGB image at render resolution, which the
// distortion pass then resamples (an 8-bit bilinear fetch is ~3× cheaper than a
// half-float one on lavapipe, and distortion needs three per pixel). Without tone mapping
// the transform is a clamp to [0, 1]. What is the same for every pixel (the adapted
// luminance's tone-mapping factor, the glare's texel scale) comes from composite.vert as flat
// varyings.
#include "frame.glsl"
#include "tonemap.glsl"
#include "camera_blur.glsl"
#include "display_encode.glsl"

layout(constant_id = 0) const bool kToneMap = false;
layout(constant_id = 1) const bool kGlare = false;   // bloom and/or lens flare (docs/rendering.md, "Bloom")
layout(constant_id = 2) const bool kHdrOut = false;  // `--hdr`: also write the linear image tone mapping reads
// Depth of field and/or motion blur: their half-size image is merged here (camera_blur.glsl).
layout(constant_id = 3) const bool kCameraBlur = false;
// A foveated frame's inset: the glare and the camera blur are the periphery's, read where
// this pixel lies in the field, the blur depth-aware by the inset's own depth
// (docs/rendering.md, "Foveated rendering", "Glare on the inset", "Depth of field and
// motion blur on the inset").
layout(constant_id = 4) const bool kInsetField = false;

layout(push_constant) uniform Draw {
    uint eye_base;
    float key;    // α
    float white;  // Y_w
    uint pad;
    uvec2 render_extent;  // the rendered part of the render-size images (hdr_color but in the inset)
    uvec2 inset_extent;   // kInsetField: the inset's viewport
    vec4 field_from_inset[2];  // kInsetField: uv_field = uv_inset · xy + zw, per eye
} draw;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 3) uniform sampler2DArray glare;  // ¼ size: texel t covers pixels 4t … 4t+3
layout(set = 0, binding = 4) uniform sampler2DArray camera_blur;  // ½ size: rgb, a = blur radius in pixels
layout(set = 0, binding = 5) uniform sampler2DArray depth;
layout(set = 0, binding = 6) uniform sampler2DArray inset_depth;  // kInsetField: the inset's own
layout(location = 0) in vec2 in_uv;
layout(location = 1) flat in vec2 in_tone;  // q, 1 / Y_w² (tonemap.glsl, composite.vert)
layout(location = 2) flat in vec2 in_glare_last;
layout(location = 3) flat in vec2 in_glare_scale;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_hdr;

// The glare is added in HDR, before tone mapping (section 4.2), read bilinearly at this
// pixel's place in the ¼-size image (so the sum over pixels is 16× the sum over texels),
// clamped to its rendered part. Clamped to 1/256 texel short of the last rendered texel's
// centre (in_glare_last), not onto it: at the centre the sampler would also read the texel
// beyond with weight 0, and beyond the rendered part the image is undefined at a render
// scale below 1 (0 · NaN = NaN). The last two or three pixel columns and rows thereby mix
// 1/256 of their neighbour texel in; one fetch and no branch (lavapipe runs both sides of a
// branch). With one rendered texel, −1/256 reads texel 0 twice (clamp to edge).
vec3 glare_at(vec2 pixel, uint eye) {
    vec2 t = min(max(pixel * 0.25 - 0.5, vec2(0.0)), in_glare_last);
    return sanitize_radiance(textureLod(glare, vec3((t + 0.5) * in_glare_scale, float(eye)), 0.0).rgb);
}

// The half-size blur, upsampled depth-aware: the bilinear weights of the four nearest
// texels, each dropped when its representative pixel's depth is another surface's (so a
// sharp foreground does not spread into a blurred background, nor the reverse); then, by
// the radius those texels carry (render pixels; × radius_scale: this image's pixels), the
// sharp pixel below ½ pixel of blur, the upsampled blur above 1½, a blend between. No
// texel of this surface near: the sharp pixel. `at`: the pixel's centre in render pixels
// (fractional for the inset's), `z`: its own depth.
vec3 with_camera_blur(vec3 sharp, vec2 at, float z, float radius_scale, uint eye) {
    ivec2 last = ivec2(draw.render_extent) - 1;
    ivec2 last_texel = last / 2;
    vec2 h = at * 0.5 - 0.5;  // in half-size texel centres
    ivec2 h0 = ivec2(floor(h));
    vec2 f = h - vec2(h0);
    vec4 sum = vec4(0.0);
    float total = 0.0;
    for (int k = 0; k < 4; ++k) {
        ivec2 corner = ivec2(k & 1, k >> 1);
        ivec2 t = clamp(h0 + corner, ivec2(0), last_texel);
        vec2 axis = mix(1.0 - f, f, vec2(corner));
        float z_texel = texelFetch(depth, ivec3(camera_blur_pixel(t, last), eye), 0).r;
        float w = same_depth(z_texel, z, kCameraBlurSameSurface) ? axis.x * axis.y : 0.0;
        sum += w * texelFetch(camera_blur, ivec3(t, eye), 0);
        total += w;
    }
    if (!(total > 0.0)) return sharp;
    vec4 blurred = sum / total;
    return mix(sharp, sanitize_radiance(blurred.rgb), clamp(blurred.a * radius_scale - 0.5, 0.0, 1.0));
}

// Where this pixel's centre lies in the periphery's render pixels: the pixel itself, or an
// inset pixel's place in the field (inset uv → field uv, scaled to the periphery's rendered
// part; inset pixel k's centre is the full frame's pixel x + k's). The glare and the camera
// blur are read there.
vec2 field_position(vec2 frag, uint eye) {
    if (!kInsetField) return frag;
    vec4 map = draw.field_from_inset[eye];
    return (frag / vec2(draw.inset_extent) * map.xy + map.zw) * vec2(draw.render_extent);
}

// The camera blur at a render-size pixel, or at an inset pixel's field position. The inset's
// projection and the field's share the near plane, so its reverse-Z depth compares with the
// periphery's as it is; its pixels are the full resolution's, so a render pixel of blur is
// full / periphery of them: the inset's width over its share of the field's
// (field_from_inset's scale) over the rendered width.
vec3 camera_blurred(vec3 sharp, ivec2 pixel, uint eye) {
    vec2 at = field_position(vec2(pixel) + 0.5, eye);
    if (!kInsetField) return with_camera_blur(sharp, at, texelFetch(depth, ivec3(pixel, eye), 0).r, 1.0, eye);
    float radius_scale = float(draw.inset_extent.x) / (draw.field_from_inset[eye].x * float(draw.render_extent.x));
    return with_camera_blur(sharp, at, texelFetch(inset_depth, ivec3(pixel, eye), 0).r, radius_scale, eye);
}

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    // One texel per pixel (the viewport is the rendered part): texelFetch, not a bilinear
    // read, whose weight-0 neighbour beyond the last rendered row or column is undefined
    // at a render scale below 1 (NaN there turned those pixels black).
    vec3 color = texelFetch(hdr_color, ivec3(ivec2(gl_FragCoord.xy), int(eye)), 0).rgb;
    color = sanitize_radiance(color);
    if (kCameraBlur) color = camera_blurred(color, ivec2(gl_FragCoord.xy), eye);
    if (kGlare) color += glare_at(field_position(gl_FragCoord.xy, eye), eye);
    if (kHdrOut) out_hdr = vec4(color, 1.0);
    if (kToneMap) color = tone_map(color, in_tone.x, in_tone.y);
    out_color = vec4(srgb_encode(clamp(color, 0.0, 1.0)), 1.0);
}
