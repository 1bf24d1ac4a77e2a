// StereoRenderer's effect knobs (render/effect_samples.hpp): a sample count is a
// specialisation constant of its pass, so a change builds the pass again with the new
// count and puts it in the old one's place in the graph; the caller recompiles.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "render/passes/ao_pass.hpp"
#include "render/passes/bloom_pass.hpp"
#include "render/passes/dof_pass.hpp"
#include "render/passes/motion_blur_pass.hpp"
#include "render/passes/shafts_pass.hpp"
#include "render/stereo_renderer.hpp"

namespace parallax {
namespace {

void check_count(int count, bool present, const char* what) {
    if (count < 0) throw std::logic_error(std::string("set_effect_samples: ") + what + ": a negative sample count");
    if (count > 0 && !present) throw std::logic_error(std::string("set_effect_samples: the scene has no ") + what);
}

// The new pass takes the old one's place in the graph; the old one lives until the swap,
// after the graph stopped using it (compile() waits for the device first).
template <typename Pass>
void rebuild(RenderGraph& graph, std::unique_ptr<Pass>& pass, std::unique_ptr<Pass> now) {
    graph.replace_pass(pass.get(), now.get());
    pass = std::move(now);
}

constexpr int EffectSamples::* kCounts[] = {&EffectSamples::bloom_taps, &EffectSamples::dof_samples,
                                           &EffectSamples::motion_blur_samples, &EffectSamples::shafts_samples,
                                           &EffectSamples::ao_samples};

}  // namespace

EffectSamples StereoRenderer::effect_samples() const {
    EffectSamples s;
    if (bloom_blur_x_) s.bloom_taps = effects_.bloom->taps;
    if (dof_) s.dof_samples = effects_.dof->samples;
    if (motion_blur_) s.motion_blur_samples = effects_.motion_blur->samples;
    if (shafts_) s.shafts_samples = effects_.shafts.value_or(ShaftsEffect{}).samples;
    if (ao_) s.ao_samples = effects_.ao->samples;
    return s;
}

EffectSamples StereoRenderer::fewest_effect_samples() const {
    EffectSamples s;
    if (bloom_blur_x_) s.bloom_taps = 3;
    if (dof_) s.dof_samples = 2;
    if (motion_blur_) s.motion_blur_samples = 2;
    if (shafts_) {
        const int block = effects_.shafts.value_or(ShaftsEffect{}).block;
        s.shafts_samples = std::max(8, block * block);
    }
    if (ao_) s.ao_samples = std::max(4, effects_.ao->block * effects_.ao->block);
    return s;
}

void StereoRenderer::set_effect_samples(const EffectSamples& samples) {
    check_count(samples.bloom_taps, bloom_blur_x_ != nullptr, "bloom");
    check_count(samples.dof_samples, dof_ != nullptr, "depth of field");
    check_count(samples.motion_blur_samples, motion_blur_ != nullptr, "motion blur");
    check_count(samples.shafts_samples, shafts_ != nullptr, "light shafts");
    check_count(samples.ao_samples, ao_ != nullptr, "ambient obscurance");
    // Merged: several knobs may each turn their own effect before the next frame.
    EffectSamples& pending = pending_effect_samples_ ? *pending_effect_samples_ : pending_effect_samples_.emplace();
    for (auto field : kCounts)
        if (samples.*field != 0) pending.*field = samples.*field;
}

bool StereoRenderer::apply_effect_sample_changes() {
    if (!pending_effect_samples_) return false;
    const EffectSamples now = effect_samples();
    EffectSamples want = now;
    for (auto field : kCounts)
        if ((*pending_effect_samples_).*field != 0) want.*field = (*pending_effect_samples_).*field;
    pending_effect_samples_.reset();
    if (want == now) return false;
    vkDeviceWaitIdle(ctx_.device());  // the old passes' pipelines may still be in flight
    if (want.bloom_taps != now.bloom_taps && want.bloom_taps > 0) {
        effects_.bloom->taps = want.bloom_taps;
        rebuild(graph_, bloom_blur_x_, std::make_unique<BloomBlurPass>(ctx_, *frame_, *effects_.bloom, BloomBlurPass::Axis::X));
        rebuild(graph_, bloom_blur_y_, std::make_unique<BloomBlurPass>(ctx_, *frame_, *effects_.bloom, BloomBlurPass::Axis::Y));
    }
    // The inputs as add_camera_passes chose them (that runs after the shafts set tone_map_input_).
    if (want.dof_samples != now.dof_samples && want.dof_samples > 0) {
        effects_.dof->samples = want.dof_samples;
        rebuild(graph_, dof_, std::make_unique<DofPass>(ctx_, *frame_, tone_map_input_, *effects_.dof));
    }
    if (want.motion_blur_samples != now.motion_blur_samples && want.motion_blur_samples > 0) {
        effects_.motion_blur->samples = want.motion_blur_samples;
        rebuild(graph_, motion_blur_, make_motion_blur(*effects_.motion_blur));
    }
    if (want.shafts_samples != now.shafts_samples && want.shafts_samples > 0) {
        ShaftsEffect shafts = effects_.shafts.value_or(ShaftsEffect{});
        shafts.samples = want.shafts_samples;
        effects_.shafts = shafts;
        rebuild(graph_, shafts_,
                std::make_unique<ShaftsPass>(ctx_, *frame_, scene_, *scene_.medium, shafts,
                                             shafts_block_sum(shafts) ? kShaftsMarchImage : kShaftsLightImage));
    }
    // The block sum, the upsample and the forward pass's read do not depend on N.
    if (want.ao_samples != now.ao_samples && want.ao_samples > 0) {
        effects_.ao->samples = want.ao_samples;
        rebuild(graph_, ao_, std::make_unique<AoPass>(ctx_, *frame_, *effects_.ao));
    }
    return true;
}

}  // namespace parallax
