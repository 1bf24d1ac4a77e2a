// Headset profiles: built-ins parse and round-trip; every kind of bad field is rejected
// with a message that names the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/hmd/hmd_profile.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

using nlohmann::json;

json valid_profile() {
    return json::parse(R"({
      "name": "example-90", "refresh_hz": 90, "eye_resolution": [1080, 1200], "ipd_m": 0.063,
      "fov": {
        "left":  {"angle_left": -0.90, "angle_right": 0.75, "angle_up": 0.85, "angle_down": -0.90},
        "right": {"angle_left": -0.75, "angle_right": 0.90, "angle_up": 0.85, "angle_down": -0.90}
      },
      "distortion": {"k1": 0.22, "k2": 0.24, "chroma": [0.994, 1.0, 1.012]},
      "photon_latency_ms": 2.0
    })");
}

// The error message for a profile, or "" if it parsed.
std::string error_of(const json& profile) {
    try {
        parse_hmd_profile(profile, "p.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(HmdProfile, ParsesTheIssueExample) {
    const HmdProfile p = parse_hmd_profile(valid_profile(), "p.json");
    EXPECT_EQ(p.name, "example-90");
    EXPECT_EQ(p.eye_resolution[0], 1080u);
    EXPECT_FLOAT_EQ(p.fov[1].angle_right, 0.90f);
    EXPECT_FLOAT_EQ(p.distortion.chroma[2], 1.012f);
}

TEST(HmdProfile, BuiltinsSpanTheFieldAndRoundTrip) {
    const auto names = builtin_hmd_names();
    ASSERT_GE(names.size(), 3u);
    bool has75 = false, has90 = false, hasHigh = false;
    for (const auto& name : names) {
        const HmdProfile p = resolve_hmd(name);
        EXPECT_EQ(p.name, name);
        has75 |= p.refresh_hz == 75 && p.eye_resolution[0] == 960;
        has90 |= p.refresh_hz == 90 && p.eye_resolution[0] == 1080;
        hasHigh |= p.eye_resolution[0] == 1832 && p.eye_resolution[1] == 1920;
        const HmdProfile again = parse_hmd_profile(to_json(p), "round trip");
        EXPECT_EQ(to_json(again), to_json(p));
        EXPECT_EQ(again.fov[0].angle_left, p.fov[0].angle_left);
    }
    EXPECT_TRUE(has75 && has90 && hasHigh);
    EXPECT_EQ(resolve_hmd(default_hmd_name()).refresh_hz, 90.0);
}

TEST(HmdProfile, ShowPrintsShortestDecimals) {
    EXPECT_NE(to_json(resolve_hmd("vive-90")).dump().find("-0.9,"), std::string::npos);
}

TEST(HmdProfile, EachRequiredFieldMissing) {
    for (const char* field : {"name", "refresh_hz", "eye_resolution", "ipd_m", "fov"}) {
        json p = valid_profile();
        p.erase(field);
        EXPECT_EQ(error_of(p), std::string("p.json: missing required field \"") + field + "\"");
    }
    for (const char* eye : {"left", "right"}) {
        json p = valid_profile();
        p["fov"].erase(eye);
        EXPECT_NE(error_of(p).find(std::string("fov: missing required field \"") + eye), std::string::npos);
        for (const char* angle : {"angle_left", "angle_right", "angle_up", "angle_down"}) {
            json q = valid_profile();
            q["fov"][eye].erase(angle);
            EXPECT_EQ(error_of(q), std::string("p.json: fov.") + eye + ": missing required field \"" +
                                       angle + "\"");
        }
    }
    for (const char* k : {"k1", "k2"}) {
        json p = valid_profile();
        p["distortion"].erase(k);
        EXPECT_NE(error_of(p).find("distortion: missing required field"), std::string::npos);
    }
}

TEST(HmdProfile, OptionalFieldsMayBeAbsent) {
    json p = valid_profile();
    p.erase("distortion");
    p.erase("photon_latency_ms");
    const HmdProfile h = parse_hmd_profile(p, "p.json");
    EXPECT_EQ(h.distortion.k1, 0.0f);
}

TEST(HmdProfile, EachWrongType) {
    const std::pair<const char*, json> cases[] = {
        {"name", 5},          {"refresh_hz", "90"}, {"eye_resolution", 1080},
        {"ipd_m", true},      {"fov", json::array()}, {"distortion", "none"},
        {"photon_latency_ms", json::object()},
    };
    for (const auto& [field, value] : cases) {
        json p = valid_profile();
        p[field] = value;
        const std::string e = error_of(p);
        EXPECT_EQ(e.rfind(std::string("p.json: ") + field + ": expected", 0), 0u) << field << ": " << e;
    }
    json p = valid_profile();
    p["eye_resolution"][1] = "1200";
    EXPECT_EQ(error_of(p), "p.json: eye_resolution[1]: expected an integer");
    p = valid_profile();
    p["fov"]["left"]["angle_up"] = nullptr;
    EXPECT_EQ(error_of(p), "p.json: fov.left.angle_up: expected a number");
    p = valid_profile();
    p["distortion"]["chroma"] = {1, 1};
    EXPECT_EQ(error_of(p), "p.json: distortion.chroma: expected an array of 3 elements");
}

TEST(HmdProfile, UnknownFieldsAnywhere) {
    json p = valid_profile();
    p["refresh"] = 90;
    EXPECT_EQ(error_of(p), "p.json: refresh: unknown field");
    p = valid_profile();
    p["fov"]["left"]["angle_center"] = 0;
    EXPECT_EQ(error_of(p), "p.json: fov.left.angle_center: unknown field");
    p = valid_profile();
    p["distortion"]["k3"] = 0;
    EXPECT_EQ(error_of(p), "p.json: distortion.k3: unknown field");
}

TEST(HmdProfile, OutOfRangeValues) {
    const std::vector<std::pair<json::json_pointer, json>> cases = {
        {json::json_pointer("/fov/left/angle_left"), 0.2},    // must be negative
        {json::json_pointer("/fov/right/angle_right"), -0.2},  // must be positive
        {json::json_pointer("/fov/left/angle_up"), 0.0},
        {json::json_pointer("/fov/left/angle_down"), 0.5},
        {json::json_pointer("/fov/left/angle_up"), 1.6},  // tan would explode
        {json::json_pointer("/refresh_hz"), 0},
        {json::json_pointer("/refresh_hz"), -90},
        {json::json_pointer("/eye_resolution/0"), 0},
        {json::json_pointer("/eye_resolution/0"), 100000},
        {json::json_pointer("/eye_resolution/0"), 1080.5},
        {json::json_pointer("/ipd_m"), 63},  // millimetres by mistake
        {json::json_pointer("/ipd_m"), 0.0},
        {json::json_pointer("/photon_latency_ms"), -1},
        {json::json_pointer("/distortion/chroma/0"), 2.0},
        {json::json_pointer("/name"), ""},
        {json::json_pointer("/name"), "bad name/"},
    };
    for (const auto& [pointer, value] : cases) {
        json p = valid_profile();
        p[pointer] = value;
        EXPECT_FALSE(error_of(p).empty()) << pointer.to_string() << " = " << value;
    }
}

TEST(HmdProfile, FilesAndResolve) {
    const auto dir = std::filesystem::temp_directory_path() / "parallax_hmd_test";
    std::filesystem::create_directories(dir);
    const auto good = dir / "good.json";
    std::ofstream(good) << valid_profile().dump();
    EXPECT_EQ(resolve_hmd(good.string()).name, "example-90");
    const auto broken = dir / "broken.json";
    std::ofstream(broken) << "{\"name\": ";
    try {
        load_hmd_profile(broken);
        FAIL() << "accepted broken JSON";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(broken.string() + ": invalid JSON", 0), 0u) << e.what();
    }
    try {
        resolve_hmd("no-such-headset");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-headset: not a built-in headset"), std::string::npos);
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace parallax
