#include "runtime/governor_curves.hpp"

#include <cmath>

#include "base/atomic_file.hpp"
#include "base/file_bytes.hpp"
#include "base/strict_json.hpp"

namespace parallax {
namespace {

using strict::json;

constexpr uint64_t kMaxCurvesFileBytes = 1u << 20;
constexpr size_t kMaxLevels = 64;

std::vector<double> numbers(const json& value, const std::string& source, const std::string& path, double lo) {
    const json& array = strict::array(value, source, path);
    std::vector<double> out;
    for (size_t i = 0; i < array.size(); ++i)
        out.push_back(strict::number_in(array[i], source, strict::element_path(path, i), lo, 1e9));
    return out;
}

GovernorCurve parse_curve(const json& value, const std::string& source, const std::string& path) {
    strict::Object o(value, source, path);
    GovernorCurve curve;
    const json& levels = strict::array(o.required("levels"), source, o.path("levels"));
    for (size_t i = 0; i < levels.size(); ++i)
        curve.levels.push_back(strict::string(levels[i], source, strict::element_path(o.path("levels"), i)));
    curve.cost = numbers(o.required("cost"), source, o.path("cost"), 1e-9);
    curve.error = numbers(o.required("error"), source, o.path("error"), 0.0);
    if (const json* m = o.optional("measured")) curve.measured = strict::string(*m, source, o.path("measured"));
    o.finish();
    if (curve.levels.empty() || curve.levels.size() > kMaxLevels)
        strict::fail(source, o.path("levels"), "expected 1 to " + std::to_string(kMaxLevels) + " levels");
    if (curve.cost.size() != curve.levels.size() || curve.error.size() != curve.levels.size())
        strict::fail(source, path, "levels, cost and error differ in length");
    if (curve.cost[0] != 1.0 || curve.error[0] != 0.0)
        strict::fail(source, path, "level 0 is full quality: its cost must be 1 and its error 0");
    return curve;
}

json to_json(const GovernorCurve& c) {
    return {{"levels", c.levels}, {"cost", c.cost}, {"error", c.error}, {"measured", c.measured}};
}

}  // namespace

std::string curves_scene_name(const std::string& scene_path, const std::string& embedded_name) {
    return scene_path.empty() ? "embedded:" + embedded_name : std::filesystem::path(scene_path).filename().string();
}

GovernorCurves load_governor_curves(const std::filesystem::path& file) {
    const std::string source = file.string();
    const json root = strict::parse(read_file_text(file, kMaxCurvesFileBytes, source), source);
    strict::Object o(root, source, "");
    GovernorCurves curves;
    curves.scene = strict::string(o.required("scene"), source, "scene");
    curves.hmd = strict::string(o.required("hmd"), source, "hmd");
    curves.scale = strict::number_in(o.required("scale"), source, "scale", 1e-3, 1.0);
    const json& knobs = o.required("knobs");
    if (!knobs.is_object() || knobs.empty()) strict::fail(source, "knobs", "expected an object of curves by knob");
    for (auto it = knobs.begin(); it != knobs.end(); ++it)
        curves.knobs[it.key()] = parse_curve(it.value(), source, "knobs." + it.key());
    o.finish();
    return curves;
}

void save_governor_curves(const std::filesystem::path& file, const GovernorCurves& curves) {
    json knobs = json::object();
    for (const auto& [name, curve] : curves.knobs) knobs[name] = to_json(curve);
    const json root = {{"scene", curves.scene}, {"hmd", curves.hmd}, {"scale", curves.scale}, {"knobs", knobs}};
    write_file_atomic(file, root.dump(2) + "\n");
}

void require_curves_match(const GovernorCurves& curves, const std::string& source, const std::string& scene,
                          const std::string& hmd, double scale) {
    auto mismatch = [&](const std::string& what, const std::string& file_value, const std::string& asked) {
        throw InputError(source + ": measured for " + what + " " + file_value + ", not " + asked);
    };
    if (curves.scene != scene) mismatch("scene", curves.scene, scene);
    if (curves.hmd != hmd) mismatch("headset", curves.hmd, hmd);
    if (std::abs(curves.scale - scale) > 1e-6) mismatch("scale", json(curves.scale).dump(), json(scale).dump());
}

GovernorCurves merge_governor_curve(const std::filesystem::path& file, const GovernorCurves& identity,
                                    const std::string& knob, const GovernorCurve& curve) {
    GovernorCurves merged = identity;
    if (std::filesystem::exists(file)) {
        merged = load_governor_curves(file);
        require_curves_match(merged, file.string(), identity.scene, identity.hmd, identity.scale);
    }
    merged.knobs[knob] = curve;
    return merged;
}

KnobCurve to_knob_curve(const std::string& name, const GovernorCurve& curve) {
    return {name, curve.cost, curve.error};
}

}  // namespace parallax
