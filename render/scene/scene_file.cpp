// Scene files (docs/formats.md): a glTF, an environment, a background, extra lights and
// the post-processing effects. Strict: unknown fields, wrong types and paths that
// leave the file's folder are errors naming the file and the JSON path.
#include <cmath>
#include <optional>

#include "base/contained_path.hpp"
#include "base/file_bytes.hpp"
#include "base/strict_json.hpp"
#include "render/image/image_io.hpp"
#include "render/scene/scene_loader.hpp"

namespace parallax {
namespace {

using strict::json;

constexpr uint64_t kMaxSceneFileBytes = 1 << 20;
constexpr double kHalfPi = 1.57079632679489661923;

class SceneFileReader {
public:
    SceneFileReader(std::filesystem::path file) : file_(std::move(file)), source_(file_.filename().string()) {
        folder_ = std::filesystem::absolute(file_).parent_path();
    }
    // For a block of another file (parse_effects): no folder, so nothing that names a path.
    explicit SceneFileReader(std::string source) : source_(std::move(source)) {}

    Scene read() {
        const json root = strict::parse(read_file_text(file_, kMaxSceneFileBytes, file_.string()), source_);
        strict::Object o(root, source_, "");
        Scene scene;
        if (const json* g = o.optional("gltf")) {
            scene = load_gltf(resolve_contained_path(strict::string(*g, source_, "gltf"), folder_, source_, "gltf"));
        }
        scene.name = file_.filename().string();
        if (const json* e = o.optional("environment")) scene.environment = environment(*e);
        if (const json* b = o.optional("background")) scene.background = color(*b, "background");
        if (const json* l = o.optional("lights")) {
            strict::array(*l, source_, "lights");
            for (size_t i = 0; i < l->size(); ++i) scene.lights.push_back(light((*l)[i], strict::element_path("lights", i)));
        }
        if (const json* m = o.optional("materials")) override_materials(*m, scene);
        if (const json* fx = o.optional("effects")) scene.effects = effects(*fx, "effects");
        if (const json* aa = o.optional("antialiasing")) scene.antialiasing = antialiasing(*aa);
        if (const json* f = o.optional("foveation")) scene.foveation = foveation(*f);
        if (const json* m = o.optional("medium")) scene.medium = medium(*m);
        if (scene.effects.shafts && !scene.medium)
            strict::fail(source_, "effects.shafts", "light shafts need a \"medium\" in the scene");
        o.finish();
        return scene;
    }

    Effects read_effects(const json& v, const std::string& path) const { return effects(v, path); }

private:
    glm::vec3 vec3(const json& v, const std::string& path, double lo, double hi) const {
        strict::array(v, source_, path, 3);
        glm::vec3 out;
        for (int i = 0; i < 3; ++i) out[i] = float(strict::number_in(v[size_t(i)], source_, strict::element_path(path, size_t(i)), lo, hi));
        return out;
    }

    // Linear RGB; above 1 is allowed (HDR), negative is not.
    glm::vec3 color(const json& v, const std::string& path) const { return vec3(v, path, 0.0, 1e6); }

    glm::vec3 direction(const json& v, const std::string& path) const {
        const glm::vec3 d = vec3(v, path, -1e6, 1e6);
        if (glm::length(d) < 1e-6f) strict::fail(source_, path, "direction must not be zero");
        return glm::normalize(d);
    }

    Environment environment(const json& v) const {
        strict::Object o(v, source_, "environment");
        Environment env;
        const json* map = o.optional("map");
        const json* constant = o.optional("constant");
        const json* sky = o.optional("sky");
        if (int(map != nullptr) + int(constant != nullptr) + int(sky != nullptr) != 1) {
            strict::fail(source_, "environment", "expected exactly one of \"map\", \"constant\" or \"sky\"");
        }
        if (const json* i = o.optional("intensity")) env.intensity = float(strict::number_in(*i, source_, o.path("intensity"), 0.0, 1e6));
        if (map) {
            env.kind = Environment::Kind::Map;
            const std::string& rel = strict::string(*map, source_, o.path("map"));
            const auto path = resolve_contained_path(rel, folder_, source_, o.path("map"));
            env.map = load_hdr_image(path);
            env.map_path = path.string();
        } else if (constant) {
            env.kind = Environment::Kind::Constant;
            env.constant = color(*constant, o.path("constant"));
        } else {
            env.kind = Environment::Kind::AnalyticSky;
            strict::Object s(*sky, source_, o.path("sky"));
            if (const json* d = s.optional("sun_direction")) env.sun_direction = direction(*d, s.path("sun_direction"));
            s.finish();
        }
        o.finish();
        return env;
    }

    // Reads the optional number `key` of `o` into `out`, range-checked.
    void number(strict::Object& o, const char* key, float& out, double lo, double hi) const {
        if (const json* n = o.optional(key)) out = float(strict::number_in(*n, source_, o.path(key), lo, hi));
    }
    void integer(strict::Object& o, const char* key, int& out, int64_t lo, int64_t hi) const {
        if (const json* n = o.optional(key)) out = int(strict::integer_in(*n, source_, o.path(key), lo, hi));
    }
    void boolean(strict::Object& o, const char* key, bool& out) const {
        if (const json* b = o.optional(key)) out = strict::boolean(*b, source_, o.path(key));
    }

    // One effect's object under `effects`: absent, nullopt; present, its defaults with the
    // fields `read` takes, and an error for any field it did not take.
    template <class Effect, class Read>
    std::optional<Effect> effect(strict::Object& parent, const std::string& key, Read read) const {
        const json* v = parent.optional(key);
        if (!v) return std::nullopt;
        strict::Object o(*v, source_, parent.path(key));
        Effect e;
        read(o, e);
        o.finish();
        return e;
    }

    // Whether the device has the sample count is the renderer's check (it knows the device).
    Antialiasing antialiasing(const json& v) const {
        strict::Object o(v, source_, "antialiasing");
        Antialiasing aa;
        if (const json* n = o.optional("msaa")) {
            const int64_t samples = strict::integer_in(*n, source_, o.path("msaa"), 1, 64);
            if ((samples & (samples - 1)) != 0)
                strict::fail(source_, o.path("msaa"), "expected a power of two (1, 2, 4, 8, 16, 32 or 64)");
            aa.msaa = uint32_t(samples);
        }
        boolean(o, "alpha_to_coverage", aa.alpha_to_coverage);
        boolean(o, "specular", aa.specular);
        if (const json* p = o.optional("post")) {
            const std::string& post = strict::string(*p, source_, o.path("post"));
            if (post == "fxaa") aa.post = PostFilter::Fxaa;
            else if (post != "none") strict::fail(source_, o.path("post"), "expected \"none\" or \"fxaa\"");
        }
        o.finish();
        return aa;
    }

    // Foveated rendering (render/scene/foveation.hpp): every field optional, bounds checked here.
    Foveation foveation(const json& v) const {
        strict::Object o(v, source_, "foveation");
        Foveation f;
        number(o, "inset", f.inset, kMinFoveationInset, kMaxFoveationInset);
        number(o, "periphery_scale", f.periphery_scale, kMinPeripheryScale, kMaxPeripheryScale);
        number(o, "blend", f.blend, 0.0, kMaxFoveationBlend);
        o.finish();
        return f;
    }

    Effects effects(const json& v, const std::string& path) const {
        strict::Object o(v, source_, path);
        Effects fx;
        if (const json* t = o.optional("tonemap")) fx.tonemap = tonemap(*t, o.path("tonemap"));
        fx.bloom = effect<BloomEffect>(o, "bloom", [&](strict::Object& e, BloomEffect& bloom) {
            number(e, "threshold", bloom.threshold, 0.0, 1e6);
            number(e, "sigma_deg", bloom.sigma_deg, 1e-3, 90.0);
            integer(e, "taps", bloom.taps, 1, 255);
            boolean(e, "importance_sampled", bloom.importance_sampled);
            number(e, "strength", bloom.strength, 0.0, 1e3);
        });
        fx.flare = effect<FlareEffect>(o, "flare", [&](strict::Object& e, FlareEffect& flare) {
            number(e, "intensity", flare.intensity, 0.0, 1e3);
        });
        fx.dof = effect<DofEffect>(o, "dof", [&](strict::Object& e, DofEffect& dof) {
            if (const json* f = e.optional("focus_m")) {
                if (f->is_string()) {
                    if (f->get<std::string>() != "auto") strict::fail(source_, e.path("focus_m"), "expected a number or \"auto\"");
                    dof.focus_auto = true;
                } else {
                    dof.focus_m = float(strict::number_in(*f, source_, e.path("focus_m"), 0.01, 1e4));
                }
            }
            number(e, "aperture_m", dof.aperture_m, 0.0, 0.1);
            integer(e, "samples", dof.samples, 1, 256);
        });
        fx.motion_blur = effect<MotionBlurEffect>(o, "motion_blur", [&](strict::Object& e, MotionBlurEffect& blur) {
            number(e, "exposure_s", blur.exposure_s, 0.0, 1.0);
            integer(e, "samples", blur.samples, 1, 64);
            boolean(e, "head_motion", blur.head_motion);
        });
        fx.shafts = effect<ShaftsEffect>(o, "shafts", [&](strict::Object& e, ShaftsEffect& shafts) { read_shafts(e, shafts); });
        fx.ao = effect<AoEffect>(o, "ao", [&](strict::Object& e, AoEffect& ao) { read_ao(e, ao); });
        o.finish();
        return fx;
    }

    // Light shafts (render/passes/shafts_pass.hpp).
    void read_shafts(strict::Object& e, ShaftsEffect& shafts) const {
        integer(e, "samples", shafts.samples, 1, 1024);
        integer(e, "block", shafts.block, 1, 8);
        sample_pattern(e, shafts.pattern);
        fraction_scale(e, shafts.divisor);
    }

    // Ambient obscurance (render/passes/ao_pass.hpp).
    void read_ao(strict::Object& e, AoEffect& ao) const {
        number(e, "radius_m", ao.radius_m, 1e-4, 1e3);
        number(e, "alpha", ao.alpha, 1e-3, 1e3);
        integer(e, "samples", ao.samples, 1, 1024);
        integer(e, "block", ao.block, 1, 8);
        sample_pattern(e, ao.pattern);
        fraction_scale(e, ao.divisor);
        if (const json* i = e.optional("indirect")) {
            const std::string& indirect = strict::string(*i, source_, e.path("indirect"));
            if (indirect == "none") ao.indirect = AoIndirect::None;
            else if (indirect == "cheap") ao.indirect = AoIndirect::Cheap;
            else if (indirect == "bleeding") ao.indirect = AoIndirect::Bleeding;
            else strict::fail(source_, e.path("indirect"), "expected \"none\", \"cheap\" or \"bleeding\"");
        }
        if (const json* m = e.optional("method")) {
            const std::string& method = strict::string(*m, source_, e.path("method"));
            if (method == "containment") ao.method = AoMethod::Containment;
            else if (method == "raymarch") ao.method = AoMethod::Raymarch;
            else strict::fail(source_, e.path("method"), "expected \"containment\" or \"raymarch\"");
        }
    }

    // The interleaved-sampling pattern of a screen effect (shafts, ao).
    void sample_pattern(strict::Object& e, ShaftsPattern& out) const {
        if (const json* p = e.optional("pattern")) {
            const std::string& pattern = strict::string(*p, source_, e.path("pattern"));
            if (pattern == "interleaved") out = ShaftsPattern::Interleaved;
            else if (pattern == "independent") out = ShaftsPattern::Independent;
            else if (pattern == "identical") out = ShaftsPattern::Identical;
            else strict::fail(source_, e.path("pattern"), "expected \"interleaved\", \"independent\" or \"identical\"");
        }
    }

    // A screen effect's resolution, "scale": 1, 0.5 or 0.25 → divisor 1, 2, 4.
    void fraction_scale(strict::Object& e, int& divisor) const {
        if (const json* sc = e.optional("scale")) {
            const double scale = strict::number(*sc, source_, e.path("scale"));
            if (scale == 1.0) divisor = 1;
            else if (scale == 0.5) divisor = 2;
            else if (scale == 0.25) divisor = 4;
            else strict::fail(source_, e.path("scale"), "expected 1, 0.5 or 0.25");
        }
    }

    Medium medium(const json& v) const {
        strict::Object o(v, source_, "medium");
        Medium m;
        number(o, "sigma_t", m.sigma_t, 0.0, 1e3);
        number(o, "sigma_s", m.sigma_s, 0.0, 1e3);
        number(o, "g", m.g, -0.99, 0.99);
        number(o, "far_m", m.far_m, 0.01, 1e4);
        if (m.sigma_s > m.sigma_t)
            strict::fail(source_, o.path("sigma_s"), "must not exceed sigma_t (a medium scatters at most what it extinguishes)");
        o.finish();
        return m;
    }

    TonemapEffect tonemap(const json& v, const std::string& path) const {
        strict::Object o(v, source_, path);
        TonemapEffect t;
        number(o, "key", t.key, 1e-4, 1e3);
        number(o, "white", t.white, 1e-3, 1e6);
        number(o, "center_weight", t.center_weight, 0.0, 1.0);
        if (const json* a = o.optional("adaptation")) {
            strict::Object e(*a, source_, o.path("adaptation"));
            number(e, "dark_to_bright_s", t.adaptation.dark_to_bright_s, 0.0, 1e4);
            number(e, "bright_to_dark_s", t.adaptation.bright_to_dark_s, 0.0, 1e4);
            e.finish();
        }
        if (const json* c = o.optional("clip_percentiles")) {
            strict::array(*c, source_, o.path("clip_percentiles"), 2);
            std::array<float, 2> clip{};
            for (size_t i = 0; i < 2; ++i)
                clip[i] = float(strict::number_in((*c)[i], source_, strict::element_path(o.path("clip_percentiles"), i),
                                                  0.0, 100.0));
            if (!(clip[0] < clip[1])) strict::fail(source_, o.path("clip_percentiles"), "low must be less than high");
            t.clip_percentiles = clip;
        }
        o.finish();
        return t;
    }

    // "materials": {"<glTF material name>": {"model": ..., model parameters}}: replaces how
    // the named materials shade (docs/formats.md); a name no material has is an error.
    void override_materials(const json& v, Scene& scene) const {
        strict::Object(v, source_, "materials");  // must be an object; every key is a name
        for (const auto& [name, value] : v.items()) {
            const std::string path = strict::member_path("materials", name);
            bool found = false;
            for (Material& m : scene.materials)
                if (m.name == name) {
                    override_material(value, path, m);
                    found = true;
                }
            if (!found) strict::fail(source_, path, "no material of that name in the glTF");
        }
    }

    void override_material(const json& v, const std::string& path, Material& m) const {
        strict::Object o(v, source_, path);
        const std::string& model = strict::string(o.required("model"), source_, o.path("model"));
        auto number = [&](const char* key, float& out, double lo, double hi) {
            if (const json* n = o.optional(key)) out = float(strict::number_in(*n, source_, o.path(key), lo, hi));
        };
        if (model == "metallic_roughness") {
            m.model = ShadingModel::MetallicRoughness;
            number("metallic", m.metallic_factor, 0.0, 1.0);
            number("roughness", m.roughness_factor, 0.0, 1.0);
        } else if (model == "pbs") {
            m.model = ShadingModel::Pbs;
            if (const json* r = o.optional("reflectivity")) m.reflectivity = vec3(*r, o.path("reflectivity"), 0.0, 1.0);
            number("smoothness", m.smoothness, 0.0, 1.0);
        } else if (model == "lambert_phong") {
            m.model = ShadingModel::LambertPhong;
            if (const json* k = o.optional("specular")) m.specular = vec3(*k, o.path("specular"), 0.0, 1.0);
            number("shininess", m.shininess, 0.0, 1e5);
        } else if (model == "mirror") {
            m.model = ShadingModel::Mirror;
        } else if (model == "refraction") {
            m.model = ShadingModel::Refraction;
            number("ior", m.ior, 1.0, 4.0);
            if (const json* n = o.optional("interfaces"))
                m.two_interfaces = strict::integer_in(*n, source_, o.path("interfaces"), 1, 2) == 2;
        } else {
            strict::fail(source_, o.path("model"),
                         "expected \"metallic_roughness\", \"pbs\", \"lambert_phong\", \"mirror\" or \"refraction\"");
        }
        if (const json* c = o.optional("base_color")) {
            const glm::vec3 rgb = vec3(*c, o.path("base_color"), 0.0, 1.0);
            m.base_color_factor = glm::vec4(rgb, m.base_color_factor.a);
        }
        if (const json* r = o.optional("rate")) {
            const std::string& rate = strict::string(*r, source_, o.path("rate"));
            if (rate == "per_pixel") m.rate = ShadingRate::PerPixel;
            else if (rate == "per_vertex") m.rate = ShadingRate::PerVertex;
            else strict::fail(source_, o.path("rate"), "expected \"per_pixel\" or \"per_vertex\"");
        }
        boolean(o, "specular_aa", m.specular_aa);
        o.finish();
    }

    // `cascaded`: the cascade knobs are read; a spot light has one map, so for it they are
    // unknown fields (rejected by finish()).
    LightShadow shadow(const json& v, const std::string& path, bool cascaded) const {
        strict::Object o(v, source_, path);
        LightShadow s;
        s.enabled = true;
        if (const json* c = cascaded ? o.optional("cascades") : nullptr)
            s.cascades = int(strict::integer_in(*c, source_, o.path("cascades"), 1, 4));
        if (const json* r = o.optional("resolution")) {
            s.resolution = int(strict::integer_in(*r, source_, o.path("resolution"), 256, 8192));
            if ((s.resolution & (s.resolution - 1)) != 0) strict::fail(source_, o.path("resolution"), "must be a power of two");
        }
        if (const json* st = o.optional("strength")) s.strength = float(strict::number_in(*st, source_, o.path("strength"), 0.0, 1.0));
        if (const json* r = o.optional("pcf_radius")) s.pcf_radius = int(strict::integer_in(*r, source_, o.path("pcf_radius"), 0, 8));
        auto number = [&](const char* key, float& out, double lo, double hi) {
            if (const json* n = o.optional(key)) out = float(strict::number_in(*n, source_, o.path(key), lo, hi));
        };
        number("depth_bias", s.depth_bias, 0.0, 16.0);
        number("normal_offset", s.normal_offset, 0.0, 16.0);
        if (cascaded) {
            number("split_lambda", s.split_lambda, 0.0, 1.0);
            number("blend_band", s.blend_band, 0.0, 0.5);
            number("distance", s.distance, 0.01, 1e6);
        }
        o.finish();
        return s;
    }

    Light light(const json& v, const std::string& path) const {
        strict::Object o(v, source_, path);
        Light l;
        const std::string& type = strict::string(o.required("type"), source_, o.path("type"));
        if (type == "directional") l.type = Light::Type::Directional;
        else if (type == "point") l.type = Light::Type::Point;
        else if (type == "spot") l.type = Light::Type::Spot;
        else strict::fail(source_, o.path("type"), "expected \"directional\", \"point\" or \"spot\"");
        // Only the fields a type uses are read; the rest stay unknown and finish() rejects them.
        if (l.type != Light::Type::Point) l.direction = direction(o.required("direction"), o.path("direction"));
        if (l.type != Light::Type::Directional) {
            l.position = vec3(o.required("position"), o.path("position"), -1e7, 1e7);
            if (const json* r = o.optional("range")) l.range = float(strict::number_in(*r, source_, o.path("range"), 1e-6, 1e7));
        }
        if (l.type == Light::Type::Spot) {
            if (const json* c = o.optional("inner_cone_angle")) l.inner_cone = float(strict::number_in(*c, source_, o.path("inner_cone_angle"), 0.0, kHalfPi));
            if (const json* c = o.optional("outer_cone_angle")) l.outer_cone = float(strict::number_in(*c, source_, o.path("outer_cone_angle"), 0.0, kHalfPi));
            if (!(l.inner_cone < l.outer_cone)) strict::fail(source_, path, "inner_cone_angle must be less than outer_cone_angle");
        }
        if (const json* c = o.optional("color")) l.color = color(*c, o.path("color"));
        if (const json* i = o.optional("intensity")) l.intensity = float(strict::number_in(*i, source_, o.path("intensity"), 0.0, 1e9));
        if (const json* s = o.optional("shadows")) l.shadow = shadow(*s, o.path("shadows"), l.type != Light::Type::Spot);
        o.finish();
        return l;
    }

    std::filesystem::path file_;
    std::string source_;
    std::filesystem::path folder_;
};

}  // namespace

Scene load_scene_file(const std::filesystem::path& file) { return SceneFileReader(file).read(); }

Effects parse_effects(const nlohmann::json& value, const std::string& source, const std::string& path) {
    return SceneFileReader(source).read_effects(value, path);
}

}  // namespace parallax
