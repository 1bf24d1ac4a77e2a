// StereoRenderer's shadow knob (runtime/shadow_knob.hpp): the cascades' resolution is the
// shadow map's size, which the shadow pass declares, so a change builds the pass again with
// it and puts it in the old one's place; the caller recompiles, and the graph allocates
// the map at the new size. The cascades' fit and the forward pass's texel size follow
// from cascades_ (update_shadows, gpu_shadows).
#include <stdexcept>

#include "render/passes/shadow_pass.hpp"
#include "render/stereo_renderer.hpp"

namespace parallax {

uint32_t StereoRenderer::shadow_resolution() const { return cascades_ ? cascades_->resolution : 0; }

void StereoRenderer::set_shadow_resolution(uint32_t texels) {
    if (!cascades_) throw std::logic_error("set_shadow_resolution: the scene has no cascaded shadows");
    if (texels < 64 || texels > 16384) throw std::logic_error("set_shadow_resolution: outside [64, 16384] texels");
    pending_shadow_resolution_ = texels;
}

bool StereoRenderer::apply_shadow_resolution_change() {
    const std::optional<uint32_t> want = pending_shadow_resolution_;
    pending_shadow_resolution_.reset();
    if (!want || *want == cascades_->resolution) return false;
    vkDeviceWaitIdle(ctx_.device());  // the old pass's pipeline may still be in flight
    cascades_->resolution = *want;
    auto now = std::make_unique<ShadowPass>(ctx_, scene_, *scene_gpu_, *frame_, *cascades_,
                                            options_.shadow_per_eye ? 2 : 1);
    graph_.replace_pass(shadow_.get(), now.get());
    shadow_ = std::move(now);
    return true;
}

}  // namespace parallax
