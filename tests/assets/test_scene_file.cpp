// Scene files: the issue's example loads; each field's wrong type, unknown fields, and
// every way of leaving the scene folder are rejected with "<file>: <json path>: ...".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "render/image/image_io.hpp"
#include "render/scene/scene_loader.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// `error` is one line that starts with `prefix`; `what` names the case in a failure.
void expect_one_line_starting(const std::string& error, const std::string& prefix, const std::string& what) {
    EXPECT_EQ(error.rfind(prefix, 0), 0u) << what << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << what << ": " << error;
}

// Every effect on with its defaults (tonemap with its adaptation block): the base the
// strictness cases change one field of.
const char* const kEveryEffect = R"({"tonemap": {"adaptation": {}}, "bloom": {}, "flare": {}, "dof": {}, "motion_blur": {}})";

class SceneFile : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("parallax_scene_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "scenes/assets");
        const float sky[2 * 1 * 4] = {1, 2, 3, 1, 4, 5, 6, 1};
        write_exr_rgb(root_ / "scenes/assets/sky.exr", 2, 1, sky);
        write_exr_rgb(root_ / "outside.exr", 2, 1, sky);
        write_gltf(make_default_scene(), root_ / "scenes/assets/room.glb");
    }
    void TearDown() override { fs::remove_all(root_); }

    json example() const {
        return json::parse(R"({
          "gltf": "assets/room.glb",
          "environment": {"map": "assets/sky.exr", "intensity": 1.0},
          "background": [0, 0, 0],
          "lights": [{"type": "directional", "direction": [-0.3, -1, -0.2], "color": [1, 1, 1], "intensity": 3.0,
                      "shadows": {"cascades": 4, "resolution": 2048, "strength": 0.6}},
                     {"type": "point", "position": [0, 2, 0], "range": 10},
                     {"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "inner_cone_angle": 0.2, "outer_cone_angle": 0.5}],
          "effects": {"bloom": {"strength": 0.1}}
        })");
    }

    fs::path write(const json& j) const {
        const fs::path file = root_ / "scenes/scene.json";
        std::ofstream(file) << j.dump();
        return file;
    }

    std::string error_of(const json& j) const {
        try {
            load_scene(write(j));
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }

    fs::path root_;
};

TEST_F(SceneFile, IssueExampleLoads) {
    const Scene s = load_scene(write(example()));
    EXPECT_EQ(s.name, "scene.json");
    EXPECT_EQ(s.environment.kind, Environment::Kind::Map);
    EXPECT_EQ(s.environment.map.width, 2u);
    EXPECT_EQ(s.environment.map.rgba[4], 4.0f);
    ASSERT_EQ(s.lights.size(), 4u);  // the glTF's sun + three from the file
    EXPECT_TRUE(s.lights[1].shadow.enabled);
    EXPECT_EQ(s.lights[1].shadow.cascades, 4);
    EXPECT_FLOAT_EQ(s.lights[1].shadow.strength, 0.6f);
    EXPECT_FALSE(s.lights[2].shadow.enabled);
    EXPECT_NEAR(glm::length(s.lights[1].direction), 1.0f, 1e-6f);
    ASSERT_TRUE(s.effects.bloom);
    EXPECT_FLOAT_EQ(s.effects.bloom->strength, 0.1f);
    EXPECT_FLOAT_EQ(s.effects.bloom->threshold, 1.5f);  // the issue's defaults for the rest
    EXPECT_FALSE(s.effects.tonemap);
    EXPECT_FALSE(s.primitives.empty());
}

TEST_F(SceneFile, ShadowFilterKnobs) {
    json j = example();
    j["lights"][0]["shadows"] = json::parse(R"({"cascades": 2, "pcf_radius": 3, "depth_bias": 2, "normal_offset": 0.5,
                                               "split_lambda": 0.4, "blend_band": 0.2, "distance": 80})");
    const LightShadow s = load_scene(write(j)).lights[1].shadow;
    EXPECT_EQ(s.pcf_radius, 3);
    EXPECT_FLOAT_EQ(s.depth_bias, 2.0f);
    EXPECT_FLOAT_EQ(s.normal_offset, 0.5f);
    EXPECT_FLOAT_EQ(s.split_lambda, 0.4f);
    EXPECT_FLOAT_EQ(s.blend_band, 0.2f);
    EXPECT_FLOAT_EQ(s.distance, 80.0f);
    j["lights"][0]["shadows"]["cascades"] = 5;
    EXPECT_NE(error_of(j).find("lights[0].shadows.cascades: value 5"), std::string::npos) << error_of(j);
    j["lights"][0]["shadows"]["cascades"] = 2;
    j["lights"][0]["shadows"]["pcf_radius"] = 9;
    EXPECT_NE(error_of(j).find("lights[0].shadows.pcf_radius: value 9"), std::string::npos) << error_of(j);
}

TEST_F(SceneFile, MaterialOverridesPickShadingModels) {
    json j = example();
    j["materials"] = json::parse(R"({
        "gold": {"model": "pbs", "reflectivity": [1, 0.8, 0.3], "smoothness": 0.9, "rate": "per_vertex"},
        "rough stone": {"model": "lambert_phong", "specular": [0.1, 0.1, 0.1], "shininess": 64, "base_color": [0.5, 0.5, 0.5]},
        "brushed steel": {"model": "mirror"},
        "red plastic": {"model": "refraction", "ior": 1.33, "interfaces": 2},
        "blue paint": {"model": "metallic_roughness", "roughness": 0.2}
    })");
    const Scene s = load_scene(write(j));
    auto named = [&](const std::string& name) -> const Material& {
        for (const Material& m : s.materials)
            if (m.name == name) return m;
        throw std::runtime_error("no " + name);
    };
    EXPECT_EQ(named("gold").model, ShadingModel::Pbs);
    EXPECT_EQ(named("gold").rate, ShadingRate::PerVertex);
    EXPECT_FLOAT_EQ(named("gold").reflectivity.g, 0.8f);
    EXPECT_FLOAT_EQ(named("gold").smoothness, 0.9f);
    EXPECT_EQ(named("rough stone").model, ShadingModel::LambertPhong);
    EXPECT_FLOAT_EQ(named("rough stone").shininess, 64.0f);
    EXPECT_FLOAT_EQ(named("rough stone").base_color_factor.r, 0.5f);
    EXPECT_EQ(named("brushed steel").model, ShadingModel::Mirror);
    EXPECT_EQ(named("red plastic").model, ShadingModel::Refraction);
    EXPECT_TRUE(named("red plastic").two_interfaces);
    EXPECT_FLOAT_EQ(named("red plastic").ior, 1.33f);
    EXPECT_FLOAT_EQ(named("blue paint").roughness_factor, 0.2f);
    EXPECT_EQ(named("ground").model, ShadingModel::MetallicRoughness);  // untouched

    j["materials"] = json::parse(R"({"marble": {"model": "pbs"}})");
    EXPECT_EQ(error_of(j), "scene.json: materials.marble: no material of that name in the glTF");
    j["materials"] = json::parse(R"({"gold": {"model": "mirror", "shininess": 3}})");
    EXPECT_EQ(error_of(j), "scene.json: materials.gold.shininess: unknown field");
    j["materials"] = json::parse(R"({"gold": {"model": "velvet"}})");
    EXPECT_NE(error_of(j).find("materials.gold.model: expected \"metallic_roughness\""), std::string::npos);
    j["materials"] = json::parse(R"({"gold": {"model": "refraction", "ior": 0.5}})");
    EXPECT_NE(error_of(j).find("materials.gold.ior: value 0.5"), std::string::npos) << error_of(j);
    j["materials"] = json::parse(R"({"gold": {"model": "pbs", "rate": "sometimes"}})");
    EXPECT_NE(error_of(j).find("materials.gold.rate: expected"), std::string::npos);
    j["materials"] = json::array();
    EXPECT_NE(error_of(j).find("materials: expected an object"), std::string::npos);
}

// A spot light has one shadow map: the filter knobs apply, the cascade knobs are unknown fields.
TEST_F(SceneFile, SpotShadowsTakeTheFilterKnobsAndRejectCascades) {
    json j = example();
    j["lights"][2]["shadows"] = json::parse(R"({"resolution": 1024, "strength": 0.5, "pcf_radius": 2,
                                               "depth_bias": 1.5, "normal_offset": 2})");
    const LightShadow s = load_scene(write(j)).lights[3].shadow;
    EXPECT_TRUE(s.enabled);
    EXPECT_EQ(s.resolution, 1024);
    EXPECT_FLOAT_EQ(s.strength, 0.5f);
    EXPECT_EQ(s.pcf_radius, 2);
    EXPECT_FLOAT_EQ(s.depth_bias, 1.5f);
    EXPECT_FLOAT_EQ(s.normal_offset, 2.0f);
    for (const char* key : {"cascades", "split_lambda", "blend_band", "distance"}) {
        json k = j;
        k["lights"][2]["shadows"][key] = 1;
        EXPECT_EQ(error_of(k), std::string("scene.json: lights[2].shadows.") + key + ": unknown field");
    }
}

TEST_F(SceneFile, EnvironmentOnlyAndConstant) {
    const Scene s = load_scene(write(json::parse(R"({"environment": {"constant": [0.5, 0.5, 0.5]}})")));
    EXPECT_EQ(s.environment.kind, Environment::Kind::Constant);
    EXPECT_TRUE(s.primitives.empty());
    const Scene sky = load_scene(write(json::parse(R"({"environment": {"sky": {"sun_direction": [0, 1, 0]}}})")));
    EXPECT_EQ(sky.environment.kind, Environment::Kind::AnalyticSky);
    EXPECT_EQ(load_scene(write(json::object())).environment.kind, Environment::Kind::None);
}

TEST_F(SceneFile, EachFieldWrongType) {
    const std::vector<std::pair<std::string, json>> cases = {
        {"/gltf", 5}, {"/environment", "sky.exr"}, {"/environment/map", 1}, {"/environment/intensity", "1"},
        {"/background", "black"}, {"/background/0", "0"}, {"/lights", json::object()}, {"/lights/0", 1},
        {"/lights/0/type", 1}, {"/lights/0/direction", "down"}, {"/lights/0/direction/1", nullptr},
        {"/lights/0/color", 1}, {"/lights/0/intensity", "3"}, {"/lights/0/shadows", true},
        {"/lights/0/shadows/cascades", 1.5}, {"/lights/0/shadows/resolution", "2048"},
        {"/lights/0/shadows/strength", "1"},
        {"/lights/1/position", 0}, {"/lights/1/range", "far"}, {"/lights/2/inner_cone_angle", "0"},
        {"/effects", json::array()},
    };
    for (const auto& [pointer, value] : cases) {
        json j = example();
        j[json::json_pointer(pointer)] = value;
        const std::string e = error_of(j);
        EXPECT_EQ(e.rfind("scene.json: ", 0), 0u) << pointer << ": " << e;
        EXPECT_NE(e.find("expected"), std::string::npos) << pointer << ": " << e;
    }
    json j = example();
    j["lights"][0]["intensity"] = "3";
    EXPECT_EQ(error_of(j), "scene.json: lights[0].intensity: expected a number");
}

TEST_F(SceneFile, EveryEffectParsesWithTheIssuesNamesAndDefaults) {
    json j = example();
    j["effects"] = json::parse(R"({
      "tonemap": {"key": 0.25, "white": 3.0, "center_weight": 0.5,
                  "adaptation": {"dark_to_bright_s": 0.2, "bright_to_dark_s": 1.5}, "clip_percentiles": [5, 95]},
      "bloom":   {"threshold": 2.0, "sigma_deg": 1.2, "taps": 7, "importance_sampled": false, "strength": 0.5},
      "flare":   {"intensity": 2.0},
      "dof":     {"focus_m": "auto", "aperture_m": 0.006, "samples": 24},
      "motion_blur": {"exposure_s": 0.01, "samples": 12, "head_motion": true}
    })");
    const Effects fx = load_scene(write(j)).effects;
    ASSERT_TRUE(fx.tonemap && fx.bloom && fx.flare && fx.dof && fx.motion_blur);
    EXPECT_FLOAT_EQ(fx.tonemap->key, 0.25f);
    EXPECT_FLOAT_EQ(fx.tonemap->white, 3.0f);
    EXPECT_FLOAT_EQ(fx.tonemap->center_weight, 0.5f);
    EXPECT_FLOAT_EQ(fx.tonemap->adaptation.dark_to_bright_s, 0.2f);
    EXPECT_FLOAT_EQ(fx.tonemap->adaptation.bright_to_dark_s, 1.5f);
    ASSERT_TRUE(fx.tonemap->clip_percentiles);
    EXPECT_FLOAT_EQ((*fx.tonemap->clip_percentiles)[1], 95.0f);
    EXPECT_FLOAT_EQ(fx.bloom->threshold, 2.0f);
    EXPECT_FLOAT_EQ(fx.bloom->sigma_deg, 1.2f);
    EXPECT_EQ(fx.bloom->taps, 7);
    EXPECT_FALSE(fx.bloom->importance_sampled);
    EXPECT_FLOAT_EQ(fx.bloom->strength, 0.5f);
    EXPECT_FLOAT_EQ(fx.flare->intensity, 2.0f);
    EXPECT_TRUE(fx.dof->focus_auto);
    EXPECT_FLOAT_EQ(fx.dof->aperture_m, 0.006f);
    EXPECT_EQ(fx.dof->samples, 24);
    EXPECT_FLOAT_EQ(fx.motion_blur->exposure_s, 0.01f);
    EXPECT_EQ(fx.motion_blur->samples, 12);
    EXPECT_TRUE(fx.motion_blur->head_motion);

    // Empty objects switch the effects on with the issue's defaults.
    j["effects"] = json::parse(R"({"tonemap": {}, "bloom": {}, "flare": {}, "dof": {"focus_m": 3}, "motion_blur": {}})");
    const Effects d = load_scene(write(j)).effects;
    EXPECT_FLOAT_EQ(d.tonemap->key, 0.18f);
    EXPECT_FLOAT_EQ(d.tonemap->white, 4.0f);
    EXPECT_FLOAT_EQ(d.tonemap->center_weight, 0.0f);
    EXPECT_FLOAT_EQ(d.tonemap->adaptation.dark_to_bright_s, 0.1f);
    EXPECT_FLOAT_EQ(d.tonemap->adaptation.bright_to_dark_s, 0.8f);
    EXPECT_FALSE(d.tonemap->clip_percentiles) << "percentile clipping is off by default";
    EXPECT_FLOAT_EQ(d.bloom->sigma_deg, 0.8f);
    EXPECT_EQ(d.bloom->taps, 9);
    EXPECT_TRUE(d.bloom->importance_sampled);
    EXPECT_FLOAT_EQ(d.bloom->strength, 1.0f);
    EXPECT_FLOAT_EQ(d.flare->intensity, 1.0f);
    EXPECT_FALSE(d.dof->focus_auto);
    EXPECT_FLOAT_EQ(d.dof->focus_m, 3.0f);
    EXPECT_FLOAT_EQ(d.dof->aperture_m, 0.004f);
    EXPECT_EQ(d.dof->samples, 16);
    EXPECT_FLOAT_EQ(d.motion_blur->exposure_s, 0.008f);
    EXPECT_EQ(d.motion_blur->samples, 8);
    EXPECT_FALSE(d.motion_blur->head_motion);
}

TEST_F(SceneFile, EffectsAreStrict) {
    const std::vector<std::pair<std::string, std::string>> unknown = {
        {"/effects/glow", "effects.glow"},
        {"/effects/tonemap/kee", "effects.tonemap.kee"},
        {"/effects/tonemap/adaptation/tau", "effects.tonemap.adaptation.tau"},
        {"/effects/bloom/radius", "effects.bloom.radius"},
        {"/effects/flare/size", "effects.flare.size"},
        {"/effects/dof/focus", "effects.dof.focus"},
        {"/effects/motion_blur/shutter", "effects.motion_blur.shutter"},
    };
    for (const auto& [pointer, path] : unknown) {
        json j = example();
        j["effects"] = json::parse(kEveryEffect);
        j[json::json_pointer(pointer)] = 1;
        EXPECT_EQ(error_of(j), "scene.json: " + path + ": unknown field");
    }
    const std::vector<std::pair<std::string, json>> wrong = {
        {"/effects/tonemap", 1}, {"/effects/tonemap/key", "0.18"}, {"/effects/tonemap/white", true},
        {"/effects/tonemap/center_weight", 2.0}, {"/effects/tonemap/adaptation", 0.1},
        {"/effects/tonemap/adaptation/dark_to_bright_s", -1}, {"/effects/tonemap/clip_percentiles", {95, 5}},
        {"/effects/tonemap/clip_percentiles", {5}}, {"/effects/bloom/taps", 2.5}, {"/effects/bloom/importance_sampled", 1},
        {"/effects/bloom/sigma_deg", 0}, {"/effects/flare/intensity", "1"}, {"/effects/dof/focus_m", "near"},
        {"/effects/dof/samples", 0}, {"/effects/motion_blur/head_motion", "no"}, {"/effects/motion_blur/exposure_s", 2},
    };
    for (const auto& [pointer, value] : wrong) {
        json j = example();
        j["effects"] = json::parse(kEveryEffect);
        j[json::json_pointer(pointer)] = value;
        expect_one_line_starting(error_of(j), "scene.json: effects.", pointer);
    }
}

// The "foveation" block (render/scene/foveation.hpp): the issue's example, defaults for
// absent fields, and one line naming the file and field for unknown fields and bad values.
TEST_F(SceneFile, FoveationParsesStrictly) {
    json j = example();
    EXPECT_FALSE(load_scene(write(j)).foveation.has_value());
    j["foveation"] = json::parse(R"({"inset": 0.4, "periphery_scale": 0.6, "blend": 0.2})");
    const Scene scene = load_scene(write(j));
    ASSERT_TRUE(scene.foveation.has_value());
    EXPECT_FLOAT_EQ(scene.foveation->inset, 0.4f);
    EXPECT_FLOAT_EQ(scene.foveation->periphery_scale, 0.6f);
    EXPECT_FLOAT_EQ(scene.foveation->blend, 0.2f);
    j["foveation"] = json::object();
    const Foveation defaults = *load_scene(write(j)).foveation;
    EXPECT_FLOAT_EQ(defaults.inset, 0.5f);
    EXPECT_FLOAT_EQ(defaults.periphery_scale, 0.5f);
    EXPECT_FLOAT_EQ(defaults.blend, 0.1f);
    j["foveation"] = json::parse(R"({"inset": 0.5, "radius": 1})");
    EXPECT_EQ(error_of(j), "scene.json: foveation.radius: unknown field");
    const std::vector<std::pair<std::string, json>> wrong = {
        {"inset", 0.0}, {"inset", 1.5}, {"inset", "half"}, {"periphery_scale", 0.0}, {"periphery_scale", 2},
        {"blend", -0.1}, {"blend", 0.6}, {"blend", true},
    };
    for (const auto& [field, value] : wrong) {
        j["foveation"] = json::object({{field, value}});
        expect_one_line_starting(error_of(j), "scene.json: foveation." + field + ": ", field);
    }
    j["foveation"] = 0.5;
    EXPECT_EQ(error_of(j).rfind("scene.json: foveation: ", 0), 0u) << error_of(j);
}

// Light shafts: the medium and the effect that tunes them (render/passes/shafts_pass.hpp).
TEST_F(SceneFile, MediumAndShafts) {
    json j = example();
    EXPECT_FALSE(load_scene(write(j)).medium) << "no medium: clear air, no shafts";
    j["medium"] = json::parse(R"({"sigma_t": 0.1, "sigma_s": 0.08, "g": 0.3, "far_m": 250})");
    j["effects"] = json::parse(R"({"shafts": {"samples": 32, "block": 8, "pattern": "identical", "scale": 0.25}})");
    const Scene scene = load_scene(write(j));
    ASSERT_TRUE(scene.medium && scene.effects.shafts);
    EXPECT_FLOAT_EQ(scene.medium->sigma_t, 0.1f);
    EXPECT_FLOAT_EQ(scene.medium->sigma_s, 0.08f);
    EXPECT_FLOAT_EQ(scene.medium->g, 0.3f);
    EXPECT_FLOAT_EQ(scene.medium->far_m, 250.0f);
    EXPECT_EQ(scene.effects.shafts->samples, 32);
    EXPECT_EQ(scene.effects.shafts->block, 8);
    EXPECT_EQ(scene.effects.shafts->pattern, ShaftsPattern::Identical);
    EXPECT_EQ(scene.effects.shafts->divisor, 4);
    j["medium"] = json::object();
    j["effects"] = json::parse(R"({"shafts": {}})");
    const Scene d = load_scene(write(j));
    EXPECT_FLOAT_EQ(d.medium->sigma_t, 0.05f);
    EXPECT_FLOAT_EQ(d.medium->sigma_s, 0.04f);
    EXPECT_FLOAT_EQ(d.medium->g, 0.0f);
    EXPECT_EQ(d.effects.shafts->samples, 64);
    EXPECT_EQ(d.effects.shafts->block, 4);
    EXPECT_EQ(d.effects.shafts->pattern, ShaftsPattern::Interleaved);
    EXPECT_EQ(d.effects.shafts->divisor, 1);

    const std::vector<std::pair<std::string, json>> wrong = {
        {"/medium/density", 1},          {"/medium/sigma_t", -0.1},       {"/medium/sigma_s", 0.5},
        {"/medium/g", 1.0},              {"/medium/far_m", 0},            {"/effects/shafts/taps", 1},
        {"/effects/shafts/samples", 0},  {"/effects/shafts/block", 16},   {"/effects/shafts/pattern", "random"},
        {"/effects/shafts/scale", 0.3},  {"/effects/shafts/scale", "half"},
    };
    for (const auto& [pointer, value] : wrong) {
        json k = j;
        k[json::json_pointer(pointer)] = value;
        const std::string field = pointer.substr(1, pointer.find('/', 1) - 1);
        expect_one_line_starting(error_of(k), "scene.json: " + field, pointer);
    }
    json k = j;
    k["medium"]["sigma_s"] = 0.5;  // more than sigma_t's 0.05
    EXPECT_EQ(error_of(k), "scene.json: medium.sigma_s: must not exceed sigma_t (a medium scatters at most what it extinguishes)");
    k = j;
    k.erase("medium");
    EXPECT_EQ(error_of(k), "scene.json: effects.shafts: light shafts need a \"medium\" in the scene");
}

// Ambient obscurance (render/passes/ao_pass.hpp): no block, no passes; every field checked.
TEST_F(SceneFile, AmbientObscurance) {
    json j = example();
    EXPECT_FALSE(load_scene(write(j)).effects.ao) << "no effects.ao: no obscurance";
    j["effects"] = json::parse(R"({"ao": {"radius_m": 0.25, "alpha": 2.5, "samples": 32, "block": 2,
        "pattern": "independent", "scale": 0.5, "indirect": "cheap", "method": "raymarch"}})");
    const Scene scene = load_scene(write(j));
    ASSERT_TRUE(scene.effects.ao);
    const AoEffect& a = *scene.effects.ao;
    EXPECT_FLOAT_EQ(a.radius_m, 0.25f);
    EXPECT_FLOAT_EQ(a.alpha, 2.5f);
    EXPECT_EQ(a.samples, 32);
    EXPECT_EQ(a.block, 2);
    EXPECT_EQ(a.pattern, ShaftsPattern::Independent);
    EXPECT_EQ(a.divisor, 2);
    EXPECT_EQ(a.indirect, AoIndirect::Cheap);
    EXPECT_EQ(a.method, AoMethod::Raymarch);
    j["effects"] = json::parse(R"({"ao": {}})");
    const AoEffect d = *load_scene(write(j)).effects.ao;
    EXPECT_FLOAT_EQ(d.radius_m, 0.5f);
    EXPECT_FLOAT_EQ(d.alpha, 1.0f);
    EXPECT_EQ(d.samples, 16);
    EXPECT_EQ(d.block, 4);
    EXPECT_EQ(d.pattern, ShaftsPattern::Interleaved);
    EXPECT_EQ(d.divisor, 1);
    EXPECT_EQ(d.indirect, AoIndirect::None);
    EXPECT_EQ(d.method, AoMethod::Containment);
    j["effects"]["ao"]["indirect"] = "bleeding";
    EXPECT_EQ(load_scene(write(j)).effects.ao->indirect, AoIndirect::Bleeding);

    const std::vector<std::pair<std::string, json>> wrong = {
        {"radius", 0.5},       {"radius_m", 0.0},  {"radius_m", -1},     {"radius_m", 1e4},   {"alpha", 0.0},
        {"alpha", 1e4},        {"samples", 0},     {"samples", 2000},    {"samples", 1.5},    {"block", 16},
        {"block", 0},          {"pattern", "blue"}, {"scale", 0.3},      {"indirect", "full"}, {"indirect", true},
        {"method", "traced"},
    };
    for (const auto& [field, value] : wrong) {
        json k = example();
        k["effects"] = json::object({{"ao", json::object({{field, value}})}});
        expect_one_line_starting(error_of(k), "scene.json: effects.ao." + field + ": ", field);
    }
    j["effects"]["ao"] = 1;
    EXPECT_EQ(error_of(j).rfind("scene.json: effects.ao: ", 0), 0u) << error_of(j);
}

TEST_F(SceneFile, UnknownFieldsAndMissingRequired) {
    json j = example();
    j["ligths"] = json::array();
    EXPECT_EQ(error_of(j), "scene.json: ligths: unknown field");
    j = example();
    j["lights"][1]["direction"] = {0, -1, 0};  // points have no direction
    EXPECT_EQ(error_of(j), "scene.json: lights[1].direction: unknown field");
    j = example();
    j["environment"]["constant"] = {1, 1, 1};
    EXPECT_NE(error_of(j).find("exactly one of"), std::string::npos);
    j = example();
    j["lights"][0].erase("type");
    EXPECT_EQ(error_of(j), "scene.json: lights[0]: missing required field \"type\"");
    j = example();
    j["lights"][0]["type"] = "area";
    EXPECT_NE(error_of(j).find("lights[0].type: expected"), std::string::npos);
    j = example();
    j["lights"][0]["intensity"] = -1;
    EXPECT_NE(error_of(j).find("lights[0].intensity: value -1"), std::string::npos);
}

TEST_F(SceneFile, PathsMayNotLeaveTheFolder) {
    json j = example();
    j["environment"]["map"] = "../outside.exr";
    EXPECT_EQ(error_of(j), "scene.json: environment.map: path leaves the scene file's folder: ../outside.exr");
    j["environment"]["map"] = "assets/../../outside.exr";
    EXPECT_NE(error_of(j).find("leaves the scene file's folder"), std::string::npos);
    j["environment"]["map"] = (root_ / "outside.exr").string();
    EXPECT_NE(error_of(j).find("environment.map: absolute paths are not allowed"), std::string::npos);
    fs::create_symlink(root_ / "outside.exr", root_ / "scenes/assets/link.exr");
    j["environment"]["map"] = "assets/link.exr";
    EXPECT_NE(error_of(j).find("through a symlink"), std::string::npos);
    fs::create_directory_symlink(root_, root_ / "scenes/up");
    j["environment"]["map"] = "up/outside.exr";
    EXPECT_NE(error_of(j).find("through a symlink"), std::string::npos);
    j["environment"]["map"] = "sky.exr";
    EXPECT_EQ(error_of(j), "scene.json: environment.map: file not found: sky.exr");
    j = example();
    j["gltf"] = "../room.glb";
    EXPECT_NE(error_of(j).find("scene.json: gltf: path leaves"), std::string::npos);
}

TEST_F(SceneFile, MissingAndBrokenFiles) {
    try {
        load_scene(root_ / "scenes/none.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("none.json: file not found"), std::string::npos);
    }
    const fs::path broken = root_ / "scenes/broken.json";
    std::ofstream(broken) << "{\"gltf\": ";
    EXPECT_THROW(load_scene(broken), InputError);
    EXPECT_THROW(load_scene(root_ / "scenes/scene.txt"), InputError);
}

}  // namespace
}  // namespace parallax
