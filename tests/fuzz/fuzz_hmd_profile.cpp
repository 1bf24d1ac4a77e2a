// load_hmd_profile on arbitrary bytes; a profile it accepts must survive to_json and parse
// back to the same JSON (what `parallax hmd show` prints can be loaded again).
#include <cstdlib>

#include "render/hmd/hmd_profile.hpp"
#include "base/input_error.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const parallax::fuzz::InputFolder folder;
    const auto file = folder.write("profile.json", data, size);
    try {
        const parallax::HmdProfile profile = parallax::load_hmd_profile(file);
        const nlohmann::json once = parallax::to_json(profile);
        if (parallax::to_json(parallax::parse_hmd_profile(once, "round trip")) != once) std::abort();
    } catch (const parallax::InputError&) {
    }
    return 0;
}
