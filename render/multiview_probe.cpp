#include "render/multiview_probe.hpp"

#include <algorithm>
#include <cmath>

#include "render/stereo_renderer.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

Scene probe_scene() {
    Scene scene;
    scene.name = "multiview probe";
    Material floor;
    floor.base_color_factor = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
    floor.metallic_factor = 0.0f;
    floor.roughness_factor = 0.5f;
    floor.double_sided = true;
    scene.materials.push_back(floor);
    for (glm::vec2 xz : {glm::vec2(-4, 4), glm::vec2(4, 4), glm::vec2(-4, -6), glm::vec2(4, -6)}) {
        Vertex v;
        v.position = glm::vec3(xz.x, -1.0f, xz.y);
        scene.vertices.push_back(v);
    }
    scene.indices = {0, 1, 3, 0, 3, 2};
    Primitive p;
    p.index_count = 6;
    p.material = 0;
    p.bounds_min = glm::vec3(-4, -1, -6);
    p.bounds_max = glm::vec3(4, -1, 4);
    scene.primitives.push_back(p);
    scene.instances.push_back(Instance{0, glm::mat4(1.0f)});
    scene.lights.push_back(Light{});
    scene.environment.kind = Environment::Kind::Constant;
    scene.environment.constant = glm::vec3(0.3f);
    return scene;
}

HmdProfile probe_hmd() {
    HmdProfile hmd;
    hmd.name = "probe";
    hmd.eye_resolution = {96, 96};
    hmd.distortion = {0.22f, 0.24f, {0.994f, 1.0f, 1.012f}};
    hmd.fov = {EyeFov{-0.9f, 0.75f, 0.85f, -0.9f}, EyeFov{-0.75f, 0.9f, 0.85f, -0.9f}};
    return hmd;
}

StereoImages render_probe(vk::VulkanContext& ctx, const Scene& scene, StereoMode mode) {
    RendererOptions options;
    options.stereo = mode;
    options.hdr_output = true;
    StereoRenderer renderer(ctx, probe_hmd(), scene, options);
    renderer.render(Pose{});
    return renderer.read_back();
}

}  // namespace

MultiviewProbe probe_multiview(vk::VulkanContext& ctx) {
    const Scene scene = probe_scene();
    const StereoImages a = render_probe(ctx, scene, StereoMode::Multiview);
    const StereoImages b = render_probe(ctx, scene, StereoMode::TwoPass);
    MultiviewProbe probe;
    for (int eye = 0; eye < 2; ++eye) {
        for (size_t i = 0; i < a.hdr[eye].size(); ++i)
            probe.max_difference = std::max(probe.max_difference, std::abs(a.hdr[eye][i] - b.hdr[eye][i]));
        for (size_t i = 0; i < a.panel[eye].size(); ++i)
            probe.max_difference = std::max(probe.max_difference, std::abs(a.panel[eye][i] - b.panel[eye][i]) / 255.0f);
    }
    probe.multiview_correct = probe.max_difference <= 1.0f / 255.0f;
    return probe;
}

StereoChoice parse_stereo_choice(const std::string& text) {
    if (text == "auto") return StereoChoice::Auto;
    if (text == "multiview") return StereoChoice::Multiview;
    if (text == "two-pass") return StereoChoice::TwoPass;
    throw InputError("--stereo: expected auto, multiview or two-pass, got '" + text + "'");
}

StereoDecision decide_stereo_mode(vk::VulkanContext& ctx, StereoChoice choice) {
    StereoDecision d;
    if (choice == StereoChoice::Multiview) {
        d.mode = StereoMode::Multiview;
        d.reason = "requested";
        return d;
    }
    if (choice == StereoChoice::TwoPass) {
        d.mode = StereoMode::TwoPass;
        d.reason = "requested";
        return d;
    }
    d.probe = probe_multiview(ctx);
    d.probed = true;
    d.mode = d.probe.multiview_correct ? StereoMode::Multiview : StereoMode::TwoPass;
    d.reason = d.probe.multiview_correct ? "multiview matches two-pass on this device"
                                         : "multiview differs from two-pass on this device (max " +
                                               std::to_string(d.probe.max_difference) + "): using two-pass";
    return d;
}

}  // namespace parallax
