// Headset profile JSON <-> HmdProfile. Every field is validated here, so the renderer can
// trust a profile: finite numbers, a field of view that builds a valid projection, a lens
// model whose magnification stays near 1.
#include "render/hmd/hmd_profile.hpp"

#include <charconv>
#include <cstdlib>

#include "base/file_bytes.hpp"
#include "base/strict_json.hpp"

namespace parallax {
namespace {

using strict::json;

// tan(angle) must stay finite and the projection well conditioned: 1.5 rad is 86 degrees,
// beyond any real headset (the widest are about 65 degrees per side).
constexpr double kMaxHalfAngle = 1.5;
constexpr double kMinAngle = 0.01;
constexpr uint64_t kMaxProfileBytes = 1 << 20;

EyeFov parse_fov(const json& value, const std::string& source, const std::string& path) {
    strict::Object o(value, source, path);
    EyeFov fov;
    fov.angle_left = float(strict::number_in(o.required("angle_left"), source, o.path("angle_left"),
                                             -kMaxHalfAngle, -kMinAngle));
    fov.angle_right = float(strict::number_in(o.required("angle_right"), source,
                                              o.path("angle_right"), kMinAngle, kMaxHalfAngle));
    fov.angle_up = float(strict::number_in(o.required("angle_up"), source, o.path("angle_up"),
                                           kMinAngle, kMaxHalfAngle));
    fov.angle_down = float(strict::number_in(o.required("angle_down"), source,
                                             o.path("angle_down"), -kMaxHalfAngle, -kMinAngle));
    o.finish();
    return fov;
}

std::array<EyeFov, 2> parse_fovs(const json& value, const std::string& source,
                                 const std::string& path) {
    strict::Object o(value, source, path);
    std::array<EyeFov, 2> fovs;
    fovs[0] = parse_fov(o.required("left"), source, o.path("left"));
    fovs[1] = parse_fov(o.required("right"), source, o.path("right"));
    o.finish();
    return fovs;
}

LensDistortion parse_distortion(const json& value, const std::string& source,
                                const std::string& path) {
    strict::Object o(value, source, path);
    LensDistortion d;
    // Real lenses have k1, k2 well inside [-1, 2]; wider values fold the image over itself.
    d.k1 = float(strict::number_in(o.required("k1"), source, o.path("k1"), -1.0, 2.0));
    d.k2 = float(strict::number_in(o.required("k2"), source, o.path("k2"), -1.0, 2.0));
    if (const json* chroma = o.optional("chroma")) {
        const auto path_c = o.path("chroma");
        strict::array(*chroma, source, path_c, 3);
        for (size_t i = 0; i < 3; ++i) {
            // Lateral colour is a few percent at most; 0.8..1.2 catches typos, not optics.
            d.chroma[i] = float(strict::number_in((*chroma)[i], source,
                                                  strict::element_path(path_c, i), 0.8, 1.2));
        }
    }
    o.finish();
    return d;
}

std::string parse_name(const json& value, const std::string& source, const std::string& path) {
    const std::string& name = strict::string(value, source, path);
    if (name.empty() || name.size() > 64) strict::fail(source, path, "expected 1 to 64 characters");
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '-' || c == '_' || c == '.';
        if (!ok) strict::fail(source, path, "only letters, digits, '-', '_' and '.' are allowed");
    }
    return name;
}

// Prints a float as its shortest decimal, so `hmd show` writes 0.9 rather than
// 0.8999999761581543; parsing that back gives the same float.
double shortest(float value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    *result.ptr = '\0';
    return std::strtod(buffer, nullptr);
}

json fov_json(const EyeFov& fov) {
    return {{"angle_left", shortest(fov.angle_left)},
            {"angle_right", shortest(fov.angle_right)},
            {"angle_up", shortest(fov.angle_up)},
            {"angle_down", shortest(fov.angle_down)}};
}

}  // namespace

HmdProfile parse_hmd_profile(const json& value, const std::string& source) {
    strict::Object o(value, source, "");
    HmdProfile p;
    p.name = parse_name(o.required("name"), source, "name");
    p.refresh_hz = strict::number_in(o.required("refresh_hz"), source, "refresh_hz", 1.0, 1000.0);
    {
        const json& res = strict::array(o.required("eye_resolution"), source, "eye_resolution", 2);
        for (size_t i = 0; i < 2; ++i) {
            p.eye_resolution[i] = uint32_t(strict::integer_in(
                res[i], source, strict::element_path("eye_resolution", i), 16, 16384));
        }
    }
    // Adult IPDs span about 51 to 77 mm; 40..90 mm leaves room for test rigs without
    // accepting a value in centimetres or millimetres by mistake.
    p.ipd_m = float(strict::number_in(o.required("ipd_m"), source, "ipd_m", 0.040, 0.090));
    p.fov = parse_fovs(o.required("fov"), source, "fov");
    if (const json* d = o.optional("distortion")) p.distortion = parse_distortion(*d, source, "distortion");
    if (const json* l = o.optional("photon_latency_ms")) {
        p.photon_latency_ms = strict::number_in(*l, source, "photon_latency_ms", 0.0, 100.0);
    }
    o.finish();
    return p;
}

HmdProfile load_hmd_profile(const std::filesystem::path& file) {
    const std::string source = file.string();
    const json value = strict::parse(read_file_text(file, kMaxProfileBytes, source), source);
    return parse_hmd_profile(value, source);
}

json to_json(const HmdProfile& p) {
    json chroma = json::array();
    for (float c : p.distortion.chroma) chroma.push_back(shortest(c));
    return {{"name", p.name},
            {"refresh_hz", p.refresh_hz},
            {"eye_resolution", {p.eye_resolution[0], p.eye_resolution[1]}},
            {"ipd_m", shortest(p.ipd_m)},
            {"fov", {{"left", fov_json(p.fov[0])}, {"right", fov_json(p.fov[1])}}},
            {"distortion",
             {{"k1", shortest(p.distortion.k1)}, {"k2", shortest(p.distortion.k2)}, {"chroma", chroma}}},
            {"photon_latency_ms", p.photon_latency_ms}};
}

}  // namespace parallax
