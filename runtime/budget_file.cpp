#include "runtime/budget_file.hpp"

#include <algorithm>

#include "base/file_bytes.hpp"
#include "base/strict_json.hpp"
#include "render/scene/scene_loader.hpp"

namespace parallax {

const std::vector<std::string> kPassCounterNames = {"vertex_shader_invocations", "clipping_primitives",
                                                    "fragment_shader_invocations", "compute_shader_invocations"};
const std::vector<std::string> kFrameCounterNames = {"draw_calls", "descriptor_binds", "pipeline_binds",
                                                     "uploaded_bytes"};

namespace {

using strict::json;

const std::vector<std::pair<std::string, MetricKind>> kKinds = {{"times", MetricKind::Times},
                                                                {"frames", MetricKind::Frames},
                                                                {"latency", MetricKind::Latency},
                                                                {"errors", MetricKind::Errors},
                                                                {"counters", MetricKind::Counters}};
constexpr int64_t kMaxFrames = 1'000'000;
constexpr int kMaxRepeats = 1000;
constexpr uint64_t kMaxBudgetFileBytes = 16u << 20;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// A path in the file, resolved against the file's folder; absolute paths stay.
std::string resolve(const std::filesystem::path& base, const std::string& path) {
    const std::filesystem::path p(path);
    return p.is_absolute() ? path : (base / p).lexically_normal().string();
}

void add_limit(std::vector<MetricLimit>& limits, const json& value, const strict::Object& owner,
               const std::string& key, const std::string& metric) {
    const std::string path = owner.path(key);
    limits.push_back({metric, strict::number_in(value, owner.source(), path, 0.0, 1e18), path});
}

// {"p50": x, "p99": y}, either or both.
void add_percentile_limits(std::vector<MetricLimit>& limits, const json& value, const std::string& source,
                           const std::string& path, const std::string& metric) {
    strict::Object o(value, source, path);
    for (const char* p : {"p50", "p99"})
        if (const json* v = o.optional(p)) add_limit(limits, *v, o, p, metric + "." + p);
    o.finish();
}

void add_counter_limits(std::vector<MetricLimit>& limits, const json& value, const std::string& source,
                        const std::string& path) {
    if (!value.is_object()) strict::fail(source, path, "expected an object");
    for (auto it = value.begin(); it != value.end(); ++it) {
        const std::string scope = it.key();  // a pass name, or "frame"
        const std::string scope_path = strict::member_path(path, scope);
        strict::Object o(it.value(), source, scope_path);
        const auto& names = scope == "frame" ? kFrameCounterNames : kPassCounterNames;
        for (const std::string& name : names)
            if (const json* v = o.optional(name)) add_limit(limits, *v, o, name, "counters." + scope + "." + name);
        o.finish();
    }
}

std::vector<MetricLimit> read_limits(const json& value, const std::string& source, const std::string& path) {
    std::vector<MetricLimit> limits;
    strict::Object o(value, source, path);
    if (const json* v = o.optional("frame_time_ms")) add_percentile_limits(limits, *v, source, o.path("frame_time_ms"), "frame_time_ms");
    if (const json* v = o.optional("pass_gpu_ms")) {
        if (!v->is_object()) strict::fail(source, o.path("pass_gpu_ms"), "expected an object of passes");
        for (auto it = v->begin(); it != v->end(); ++it)
            add_percentile_limits(limits, it.value(), source, strict::member_path(o.path("pass_gpu_ms"), it.key()),
                                  "pass_gpu_ms." + it.key());
    }
    for (const char* count : {"missed_frames", "refreshes_without_new_frame"})
        if (const json* v = o.optional(count)) add_limit(limits, *v, o, count, count);
    for (const char* metric : {"motion_to_photon_ms", "prediction_error_deg", "display_error_deg"})
        if (const json* v = o.optional(metric)) add_percentile_limits(limits, *v, source, o.path(metric), metric);
    if (const json* v = o.optional("counters")) add_counter_limits(limits, *v, source, o.path("counters"));
    o.finish();
    return limits;
}

const std::string& one_of(const json& value, const std::string& source, const std::string& path,
                          const std::vector<std::string>& allowed) {
    const std::string& s = strict::string(value, source, path);
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        strict::fail(source, path, "expected one of " + list + ", got '" + s + "'");
    }
    return s;
}

BudgetCase read_case(const json& value, const std::string& source, const std::string& path,
                     const std::filesystem::path& base) {
    BudgetCase c;
    c.path = path;
    strict::Object o(value, source, path);
    c.name = strict::string(o.required("name"), source, o.path("name"));
    if (c.name.empty() || c.name.find_first_of("<>&\"'|\n") != std::string::npos)
        strict::fail(source, o.path("name"), "expected a non-empty name without < > & \" ' | or newlines");
    ReplaySpec& s = c.spec;
    s.work_counters = true;
    if (const json* v = o.optional("scene")) s.scene = resolve(base, strict::string(*v, source, o.path("scene")));
    if (const json* v = o.optional("hmd")) {
        // A built-in name, or a profile file (ends in .json) beside the budget file.
        const std::string& h = strict::string(*v, source, o.path("hmd"));
        s.hmd = h.size() > 5 && h.substr(h.size() - 5) == ".json" ? resolve(base, h) : h;
    }
    const json* trace = o.optional("trace");
    const json* pose = o.optional("pose");
    if (trace && pose) strict::fail(source, path, "\"trace\" and \"pose\" exclude each other");
    if (trace) s.trace = resolve(base, strict::string(*trace, source, o.path("trace")));
    if (pose) s.still = one_of(*pose, source, o.path("pose"), {"still"}) == "still";
    s.max_frames = strict::integer_in(o.required("frames"), source, o.path("frames"), 1, kMaxFrames);
    if (const json* v = o.optional("mode")) s.offline = one_of(*v, source, o.path("mode"), {"offline", "realtime"}) == "offline";
    else s.offline = true;
    if (const json* v = o.optional("stereo")) s.stereo = one_of(*v, source, o.path("stereo"), {"auto", "multiview", "two-pass"});
    if (const json* v = o.optional("distortion")) s.distortion = one_of(*v, source, o.path("distortion"), {"mesh", "per-pixel"});
    if (const json* v = o.optional("panel")) s.panel = one_of(*v, source, o.path("panel"), {"native", "follow-scale"});
    if (const json* v = o.optional("scale")) s.scale = float(strict::number_in(*v, source, o.path("scale"), 0.05, 1.0));
    if (const json* v = o.optional("rate")) s.rate = strict::number_in(*v, source, o.path("rate"), 1.0, 1000.0);
    if (const json* v = o.optional("governor")) s.no_governor = !strict::boolean(*v, source, o.path("governor"));
    if (const json* v = o.optional("timewarp")) s.no_timewarp = !strict::boolean(*v, source, o.path("timewarp"));
    if (const json* v = o.optional("predictor")) s.predictor = strict::string(*v, source, o.path("predictor"));
    if (const json* v = o.optional("effects")) s.effects = parse_effects(*v, source, o.path("effects"));
    if (const json* v = o.optional("image_hashes")) {
        c.image_hashes = strict::boolean(*v, source, o.path("image_hashes"));
        if (c.image_hashes && !s.offline)
            strict::fail(source, o.path("image_hashes"),
                         "needs \"mode\": \"offline\" (a realtime frame's pose depends on the machine's timing)");
    }
    if (const json* v = o.optional("limits")) c.limits = read_limits(*v, source, o.path("limits"));
    o.finish();
    return c;
}

}  // namespace

const char* to_string(MetricKind kind) {
    for (const auto& [name, k] : kKinds)
        if (k == kind) return name.c_str();
    return "?";
}

MetricKind kind_of_metric(const std::string& metric) {
    if (starts_with(metric, "frame_time_ms") || starts_with(metric, "pass_gpu_ms")) return MetricKind::Times;
    if (starts_with(metric, "missed_frames") || starts_with(metric, "refreshes_without_new_frame")) return MetricKind::Frames;
    if (starts_with(metric, "motion_to_photon_ms")) return MetricKind::Latency;
    if (starts_with(metric, "counters.")) return MetricKind::Counters;
    return MetricKind::Errors;
}

BudgetFile load_budget_file(const std::filesystem::path& path) {
    BudgetFile file;
    file.source = path.string();
    const std::string& source = file.source;
    const json root = strict::parse(read_file_text(path, kMaxBudgetFileBytes, source), source);
    strict::Object o(root, source, "");
    if (const json* v = o.optional("enforce")) {
        const json& list = strict::array(*v, source, o.path("enforce"));
        std::vector<std::string> names;
        for (const auto& [name, kind] : kKinds) names.push_back(name);
        for (size_t i = 0; i < list.size(); ++i) {
            const std::string& name = one_of(list[i], source, strict::element_path(o.path("enforce"), i), names);
            for (const auto& [n, kind] : kKinds)
                if (n == name) file.enforce.insert(kind);
        }
    } else {
        for (const auto& [name, kind] : kKinds) file.enforce.insert(kind);
    }
    if (const json* v = o.optional("repeats")) file.repeats = int(strict::integer_in(*v, source, o.path("repeats"), 1, kMaxRepeats));
    if (const json* v = o.optional("alpha")) file.comparison.alpha = strict::number_in(*v, source, o.path("alpha"), 1e-9, 0.5);
    if (const json* v = o.optional("min_effect")) file.comparison.min_effect = strict::number_in(*v, source, o.path("min_effect"), 0.0, 10.0);
    if (const json* v = o.optional("counter_tolerance")) file.counter_tolerance = strict::number_in(*v, source, o.path("counter_tolerance"), 0.0, 10.0);
    const json& cases = strict::array(o.required("cases"), source, o.path("cases"));
    if (cases.empty()) strict::fail(source, o.path("cases"), "expected at least one case");
    const std::filesystem::path base = path.parent_path();
    for (size_t i = 0; i < cases.size(); ++i) {
        file.cases.push_back(read_case(cases[i], source, strict::element_path("cases", i), base));
        for (size_t j = 0; j + 1 < file.cases.size(); ++j)
            if (file.cases[j].name == file.cases.back().name)
                strict::fail(source, strict::element_path("cases", i) + ".name", "duplicate case name '" + file.cases[j].name + "'");
    }
    o.finish();
    return file;
}

}  // namespace parallax
