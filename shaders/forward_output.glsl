// What the forward pass's fragment shaders (forward.frag, forward_sky.frag) write. Into the
// HDR image: the radiance clamped at half float's largest value, NaN dropped (a 10^6-lux
// light on a tight lobe exceeds 65504, which a driver may store as Inf; the passes that draw
// onto the image, the light shafts' extinction, rely on neither being there). With
// DISPLAY_ENCODED (render/passes/forward_pass.hpp, ForwardPass::set_display_output: a frame
// with nothing between the forward pass and the display encoding) the pass writes the
// display image itself, as the composite would have: clamped to [0, 1] and sRGB-encoded,
// alpha 1, and the frame has no composite pass.
#include "display_encode.glsl"

layout(constant_id = 18) const bool DISPLAY_ENCODED = false;

vec4 forward_output(vec3 color, float alpha) {
    color = mix(min(color, vec3(65504.0)), vec3(0.0), isnan(color));
    if (DISPLAY_ENCODED) return vec4(srgb_encode(clamp(color, 0.0, 1.0)), 1.0);
    return vec4(color, alpha);
}
