// StereoRenderer's environment-lighting knob (runtime/ibl_knob.hpp): the level is a
// specialisation constant of the forward shaders (brdf.glsl IBL_LEVEL), so a change sets it
// on the forward passes, the frame's and a foveated frame's inset's, and the recompile
// builds their pipelines again; the IBL maps themselves stay as they are.
#include <algorithm>
#include <stdexcept>

#include "render/passes/forward_pass.hpp"
#include "render/stereo_renderer.hpp"

namespace parallax {

int StereoRenderer::ibl_level_count() const {
    if (scene_.environment.kind == Environment::Kind::None) return 1;
    const auto& materials = scene_gpu_->materials();
    const bool ggx = std::any_of(materials.begin(), materials.end(), [](const Material& m) {
        return m.model == ShadingModel::MetallicRoughness || m.model == ShadingModel::Pbs;
    });
    return ggx ? 3 : 1;
}

int StereoRenderer::ibl_level() const { return int(forward_->ibl_level()); }

void StereoRenderer::set_ibl_level(int level) {
    if (level < 0 || level >= ibl_level_count())
        throw std::logic_error("set_ibl_level: level " + std::to_string(level) + " outside [0, " +
                               std::to_string(ibl_level_count()) + ")");
    pending_ibl_level_ = level;
}

bool StereoRenderer::apply_ibl_level_change() {
    const std::optional<int> want = pending_ibl_level_;
    pending_ibl_level_.reset();
    if (!want || *want == ibl_level()) return false;
    vkDeviceWaitIdle(ctx_.device());  // the old pipelines may still be in flight
    for (ForwardPass* pass : {forward_.get(), forward_inset_.get()})
        if (pass) pass->set_ibl_level(uint32_t(*want));
    return true;
}

}  // namespace parallax
