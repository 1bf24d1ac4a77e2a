#include "tests/render/golden_cases.hpp"

#include <stdexcept>

#include "render/hmd/hmd_profile.hpp"
#include "render/scene/scene_loader.hpp"
#include "runtime/scene_setup.hpp"

namespace parallax::testing {

std::vector<GoldenCase> golden_cases() {
    const std::filesystem::path khronos = std::filesystem::path(PARALLAX_SHARED_DATA) / "gltf" / "khronos";
    auto model = [&](const std::string& name) {
        return GoldenCase{name, khronos / name / "glTF-Binary" / (name + ".glb")};
    };
    return {GoldenCase{"default", {}}, model("BoxTextured"), model("AlphaBlendModeTest")};
}

const GoldenCase& golden_case(const std::string& name) {
    static const std::vector<GoldenCase> cases = golden_cases();
    for (const GoldenCase& c : cases)
        if (c.name == name) return c;
    throw std::logic_error("no golden case '" + name + "'");
}

std::filesystem::path golden_file(const std::string& name, int eye) {
    return std::filesystem::path(PARALLAX_SOURCE_DIR) / "tests" / "golden" / (name + "_" + eye_name(eye) + ".png");
}

const char* eye_name(int eye) { return eye == 0 ? "left" : "right"; }

StereoImages render_golden(vk::VulkanContext& ctx, const GoldenCase& golden) {
    HmdProfile hmd = resolve_hmd(default_hmd_name());
    hmd.eye_resolution = {216, 240};
    const std::string path = golden.scene_file.string();
    Scene scene = load_scene_or_default(path);
    light_if_unlit(scene, path);
    const Pose head = initial_pose(scene, hmd, path, std::nullopt);
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    StereoRenderer renderer(ctx, hmd, scene, options);
    renderer.render(head);
    return renderer.read_back();
}

}  // namespace parallax::testing
