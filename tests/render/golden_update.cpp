// Rewrites the golden images in tests/golden/ (scripts/update-goldens.sh runs it). It is a
// tool, not a test: it renders the cases exactly as render_golden_test does, with the
// validation layer on, writes every PNG only after all rendered cleanly, prints how far
// each new image is from the one it replaces, and never reports a pass — whether the new
// images are right is for a person to judge by looking at them.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <vector>

#include "render/image/image_io.hpp"
#include "tests/render/golden_cases.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

struct NewGolden {
    std::filesystem::path file;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

std::string change_from_previous(const NewGolden& g) {
    if (!std::filesystem::exists(g.file)) return "new file";
    const TextureImage old = load_image_rgba8(g.file);
    if (old.width != g.width || old.height != g.height) return "size changed";
    return "max difference to the previous image " + std::to_string(max_channel_difference(old.rgba8, g.rgba)) + "/255";
}

int update_goldens() {
    vk::ContextOptions options;
    options.validation = true;
    vk::VulkanContext ctx(options);
    std::vector<NewGolden> goldens;
    for (const GoldenCase& c : golden_cases()) {
        if (!c.scene_file.empty() && !std::filesystem::exists(c.scene_file)) {
            std::fprintf(stderr, "update-goldens: %s: missing input %s (../shared/data)\n", c.name.c_str(),
                         c.scene_file.c_str());
            return 1;
        }
        const StereoImages images = render_golden(ctx, c);
        for (int eye = 0; eye < 2; ++eye)
            goldens.push_back({golden_file(c.name, eye), images.panel_width, images.panel_height, images.panel[eye]});
    }
    for (const std::string& m : ctx.validation_messages()) std::fprintf(stderr, "validation: %s\n", m.c_str());
    if (ctx.validation_message_count() > 0) {
        std::fprintf(stderr, "update-goldens: validation messages; nothing written\n");
        return 1;
    }
    for (const NewGolden& g : goldens) {
        const std::string change = change_from_previous(g);
        write_png_rgba8(g.file, g.width, g.height, g.rgba.data());
        std::printf("wrote %s (%s)\n", g.file.c_str(), change.c_str());
    }
    std::printf("%zu golden images rewritten. This is not a test result: look at every image, then commit\n"
                "them with a message saying why they changed.\n",
                goldens.size());
    return 0;
}

}  // namespace
}  // namespace parallax::testing

int main() {
    try {
        return parallax::testing::update_goldens();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "update-goldens: %s\n", e.what());
        return 1;
    }
}
