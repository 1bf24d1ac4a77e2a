#include "runtime/budget_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "base/file_bytes.hpp"
#include "base/fnv1a.hpp"
#include "base/input_error.hpp"
#include "base/strict_json.hpp"
#include "runtime/frame/replay_report.hpp"

namespace parallax {
namespace {

using nlohmann::json;

constexpr uint64_t kMaxBaselineBytes = 512u << 20;

uint64_t counter_value(const PassCounters& c, const std::string& name) {
    if (name == "vertex_shader_invocations") return c.vertex_shader_invocations;
    if (name == "clipping_primitives") return c.clipping_primitives;
    if (name == "fragment_shader_invocations") return c.fragment_shader_invocations;
    return c.compute_shader_invocations;
}

// The largest value any frame had: the same for any number of frames of a still pose, and
// for an offline replay the same every run.
void add_counters(const FrameWorkCounters& frame, std::map<std::string, double>& values) {
    std::map<std::string, double> this_frame;
    for (const PassCounters& pass : frame.passes)
        for (const std::string& name : kPassCounterNames)
            this_frame["counters." + pass.pass + "." + name] += double(counter_value(pass, name));
    this_frame["counters.frame.draw_calls"] = frame.draw_calls;
    this_frame["counters.frame.descriptor_binds"] = frame.descriptor_binds;
    this_frame["counters.frame.pipeline_binds"] = frame.pipeline_binds;
    this_frame["counters.frame.uploaded_bytes"] = double(frame.uploaded_bytes);
    for (const auto& [metric, value] : this_frame) values[metric] = std::max(values[metric], value);
}

std::string format_value(double v) {
    char text[64];
    if (std::isnan(v)) return "n/a";
    if (std::floor(v) == v && std::abs(v) < 1e15) std::snprintf(text, sizeof text, "%.0f", v);
    else std::snprintf(text, sizeof text, "%.3f", v);
    return text;
}

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

void judge(Check& check, bool over, const std::string& why) {
    if (!over) return;
    check.status = check.enforced ? CheckStatus::Fail : CheckStatus::Noted;
    check.message = why + (check.enforced ? "" : std::string(" (not enforced: ") + to_string(check.kind) + " are noted only)");
}

void add_sample_comparisons(const BudgetFile& file, const CaseMeasurement& m, const BaselineCase& base,
                            std::vector<Check>& checks) {
    for (const auto& [metric, current] : m.samples) {
        const auto it = base.samples.find(metric);
        if (it == base.samples.end()) continue;
        Check c;
        c.case_name = m.name;
        c.metric = "baseline." + metric;
        c.kind = kind_of_metric(metric);
        c.enforced = file.enforce.count(c.kind) > 0;
        const SampleComparison cmp = compare_samples(it->second, current, file.comparison);
        c.value = cmp.current_median;
        c.baseline = cmp.baseline_median;
        c.comparison = cmp;
        c.change = to_string(cmp.change);
        char why[200];
        std::snprintf(why, sizeof why, "regressed: median %s -> %s (%+.1f%%), Mann-Whitney p = %.2g",
                      format_value(cmp.baseline_median).c_str(), format_value(cmp.current_median).c_str(),
                      100.0 * cmp.effect, cmp.p);
        judge(c, cmp.change == Change::Regressed, why);
        checks.push_back(c);
    }
}

void add_counter_comparisons(const BudgetFile& file, const CaseMeasurement& m, const BaselineCase& base,
                             std::vector<Check>& checks) {
    for (const auto& [metric, old_value] : base.counters) {
        const auto it = m.values.find(metric);
        if (it == m.values.end()) continue;
        Check c;
        c.case_name = m.name;
        c.metric = "baseline." + metric;
        c.kind = MetricKind::Counters;
        c.enforced = file.enforce.count(c.kind) > 0;
        c.value = it->second;
        c.baseline = old_value;
        const double allowed = file.counter_tolerance * std::abs(old_value);
        const double diff = c.value - old_value;
        c.change = diff > allowed ? "regressed" : (diff < -allowed ? "improved" : "same");
        judge(c, diff > allowed,
              "regressed: " + format_value(old_value) + " -> " + format_value(c.value) + " (tolerance " +
                  format_value(100.0 * file.counter_tolerance) + "%)");
        checks.push_back(c);
    }
}

std::string hex(uint64_t hash) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

// The frames' hashes must be the baseline's, frame for frame: any change of the image is
// "changed" (a counter-like check: exact, enforced with the counters).
void add_image_hash_comparison(const BudgetFile& file, const CaseMeasurement& m, const std::vector<uint64_t>& old,
                               std::vector<Check>& checks) {
    Check c;
    c.case_name = m.name;
    c.metric = "baseline.image_hashes";
    c.kind = MetricKind::Counters;
    c.enforced = file.enforce.count(c.kind) > 0;
    size_t differing = 0, first = 0;
    const size_t common = std::min(old.size(), m.image_hashes.size());
    for (size_t i = common; i-- > 0;)
        if (old[i] != m.image_hashes[i]) {
            ++differing;
            first = i;
        }
    c.value = double(differing);
    c.baseline = double(old.size());
    const bool changed = differing > 0 || old.size() != m.image_hashes.size();
    c.change = changed ? "changed" : "same";
    std::string why = "changed: ";
    if (old.size() != m.image_hashes.size())
        why += std::to_string(m.image_hashes.size()) + " frames hashed, the baseline has " + std::to_string(old.size());
    else
        why += std::to_string(differing) + " of " + std::to_string(old.size()) + " frames' images differ (first: frame " +
               std::to_string(first) + ")";
    judge(c, changed, why);
    checks.push_back(c);
}

// Repeats of an offline case must render the same images: if not, the renderer is not
// deterministic and no hash baseline can hold.
void add_image_hash_repeat_check(const BudgetFile& file, const CaseMeasurement& m, std::vector<Check>& checks) {
    Check c;
    c.case_name = m.name;
    c.metric = "image_hashes.repeatable";
    c.kind = MetricKind::Counters;
    c.enforced = file.enforce.count(c.kind) > 0;
    c.value = m.image_hashes_repeat ? 1.0 : 0.0;
    judge(c, !m.image_hashes_repeat, "the repeats of this offline case rendered different images");
    checks.push_back(c);
}

std::map<std::string, std::vector<double>> read_samples(const json& value, const std::string& source,
                                                        const std::string& path) {
    std::map<std::string, std::vector<double>> samples;
    if (!value.is_object()) strict::fail(source, path, "expected an object");
    for (auto it = value.begin(); it != value.end(); ++it) {
        const std::string p = strict::member_path(path, it.key());
        const json& list = strict::array(it.value(), source, p);
        auto& out = samples[it.key()];
        for (size_t i = 0; i < list.size(); ++i)
            out.push_back(list[i].is_null() ? NAN : strict::number(list[i], source, strict::element_path(p, i)));
    }
    return samples;
}

}  // namespace

uint64_t panel_image_hash(const StereoImages& images) {
    const uint32_t size[2] = {images.panel_width, images.panel_height};
    uint64_t h = fnv1a(size, sizeof size);
    for (const auto& eye : images.panel) h = fnv1a(eye.data(), eye.size(), h);
    return h;
}

CaseMeasurement measure_case(const BudgetCase& budget_case, const ReplaySession& session,
                             const std::vector<ReplayLoopRun>& runs,
                             const std::vector<std::vector<uint64_t>>& image_hashes) {
    CaseMeasurement m;
    m.name = budget_case.name;
    std::vector<FrameRecord> all;
    int64_t refreshes_without_new_frame = 0;
    for (const ReplayLoopRun& run : runs) {
        const auto& frames = run.result.frames;
        all.insert(all.end(), frames.begin(), frames.end());
        refreshes_without_new_frame += summarize(frames, run.result.refresh_period_ns).refreshes_without_new_frame;
        for (const FrameRecord& f : frames) {
            m.samples["frame_time_ms"].push_back(f.frame_ms);
            m.samples["motion_to_photon_ms"].push_back(double(f.display_ns - f.pose_sample_ns) * 1e-6);
            m.samples["prediction_error_deg"].push_back(f.prediction_error_deg);
            m.samples["display_error_deg"].push_back(f.display_error_deg);
            std::map<std::string, double> pass_ms;
            for (const GpuPassSlice& s : f.gpu_passes) pass_ms[s.pass] += double(s.end_ns - s.begin_ns) * 1e-6;
            for (const auto& [pass, ms] : pass_ms) m.samples["pass_gpu_ms." + pass].push_back(ms);
        }
        for (const FrameWorkCounters& c : run.counters) add_counters(c, m.values);
    }
    m.frames = all.size();
    if (!image_hashes.empty()) {
        m.image_hashes = image_hashes.front();
        for (const auto& run : image_hashes) m.image_hashes_repeat &= run == image_hashes.front();
    }
    for (const auto& [metric, samples] : m.samples) {
        const Percentiles p = percentiles(samples);
        m.values[metric + ".p50"] = p.p50;
        m.values[metric + ".p99"] = p.p99;
    }
    m.values["missed_frames"] = double(std::count_if(all.begin(), all.end(), [](const FrameRecord& f) { return f.missed; }));
    m.values["refreshes_without_new_frame"] = double(refreshes_without_new_frame);
    const ReplaySpec& spec = session.spec();
    m.info = {{"scene", session.scene_label()},
              {"hmd", session.hmd().name},
              {"trace", session.trace_name()},
              {"mode", spec.offline ? "offline" : "realtime"},
              {"stereo", to_string(session.stereo().mode)},
              {"refresh_hz", session.refresh_hz()},
              {"repeats", runs.size()},
              {"passes", session.renderer().pass_names()}};
    return m;
}

Baseline load_baseline(const std::filesystem::path& path) {
    Baseline b;
    b.source = path.string();
    const json root = strict::parse(read_file_text(path, kMaxBaselineBytes, b.source), b.source);
    if (!root.is_object() || !root.contains("cases"))
        strict::fail(b.source, "", "not a parallax budget report (no \"cases\")");
    const json& cases = strict::array(root["cases"], b.source, "cases");
    for (size_t i = 0; i < cases.size(); ++i) {
        const std::string path_i = strict::element_path("cases", i);
        if (!cases[i].is_object()) strict::fail(b.source, path_i, "expected an object");
        const json& c = cases[i];
        for (const char* key : {"name", "samples", "values"})
            if (!c.contains(key)) strict::fail(b.source, path_i, std::string("missing field \"") + key + "\"");
        BaselineCase& out = b.cases[strict::string(c["name"], b.source, path_i + ".name")];
        out.samples = read_samples(c["samples"], b.source, path_i + ".samples");
        if (!c["values"].is_object()) strict::fail(b.source, path_i + ".values", "expected an object");
        for (auto it = c["values"].begin(); it != c["values"].end(); ++it)
            if (it.key().rfind("counters.", 0) == 0)
                out.counters[it.key()] = strict::number(it.value(), b.source, path_i + ".values." + it.key());
        if (c.contains("image_hashes")) {
            const std::string p = path_i + ".image_hashes";
            const json& list = strict::array(c["image_hashes"], b.source, p);
            std::vector<uint64_t> hashes;
            for (size_t k = 0; k < list.size(); ++k) {
                const std::string& text = strict::string(list[k], b.source, strict::element_path(p, k));
                char* end = nullptr;
                const unsigned long long v = std::strtoull(text.c_str(), &end, 16);
                if (text.size() != 16 || *end != '\0')
                    strict::fail(b.source, strict::element_path(p, k), "expected 16 hex digits");
                hashes.push_back(v);
            }
            out.image_hashes = std::move(hashes);
        }
    }
    return b;
}

const char* to_string(CheckStatus status) {
    switch (status) {
        case CheckStatus::Pass: return "pass";
        case CheckStatus::Fail: return "fail";
        case CheckStatus::Noted: return "noted";
    }
    return "?";
}

std::vector<Check> evaluate(const BudgetFile& file, const std::vector<CaseMeasurement>& cases, const Baseline* baseline) {
    std::vector<Check> checks;
    for (size_t i = 0; i < cases.size(); ++i) {
        const CaseMeasurement& m = cases[i];
        const BudgetCase& bc = file.cases[i];
        for (const MetricLimit& limit : bc.limits) {
            const auto it = m.values.find(limit.metric);
            if (it == m.values.end()) {
                std::string passes;
                for (const auto& p : m.info.value("passes", json::array()))
                    passes += (passes.empty() ? "" : ", ") + p.get<std::string>();
                throw InputError(file.source + ": " + limit.path + ": case '" + m.name +
                                 "' measures no such metric (its passes: " + passes + ")");
            }
            Check c;
            c.case_name = m.name;
            c.metric = limit.metric;
            c.kind = kind_of_metric(limit.metric);
            c.enforced = file.enforce.count(c.kind) > 0;
            c.value = it->second;
            c.limit = limit.limit;
            judge(c, !(c.value <= limit.limit), "over budget: " + format_value(c.value) + " > " + format_value(limit.limit));
            checks.push_back(c);
        }
        if (bc.image_hashes && file.repeats > 1) add_image_hash_repeat_check(file, m, checks);
        if (!baseline) continue;
        const auto base = baseline->cases.find(m.name);
        if (base == baseline->cases.end()) continue;
        add_sample_comparisons(file, m, base->second, checks);
        add_counter_comparisons(file, m, base->second, checks);
        if (bc.image_hashes && base->second.image_hashes)
            add_image_hash_comparison(file, m, *base->second.image_hashes, checks);
    }
    return checks;
}

bool any_failed(const std::vector<Check>& checks) {
    return std::any_of(checks.begin(), checks.end(), [](const Check& c) { return c.status == CheckStatus::Fail; });
}

json budget_report_json(const BudgetFile& file, const std::vector<CaseMeasurement>& cases,
                        const std::vector<Check>& checks, const std::string& baseline_source) {
    json enforce = json::array();
    for (MetricKind k : file.enforce) enforce.push_back(to_string(k));
    json out_cases = json::array();
    for (const CaseMeasurement& m : cases) {
        json samples = json::object();
        for (const auto& [metric, values] : m.samples) {
            json list = json::array();
            for (double v : values) list.push_back(std::isnan(v) ? json(nullptr) : json(v));
            samples[metric] = list;
        }
        json values = json::object();
        for (const auto& [metric, v] : m.values) values[metric] = std::isnan(v) ? json(nullptr) : json(v);
        json c = {{"name", m.name}, {"frames", m.frames}, {"info", m.info}, {"values", values}, {"samples", samples}};
        if (!m.image_hashes.empty()) {
            json hashes = json::array();
            for (uint64_t h : m.image_hashes) hashes.push_back(hex(h));
            c["image_hashes"] = hashes;
        }
        out_cases.push_back(c);
    }
    json out_checks = json::array();
    for (const Check& c : checks) {
        json j = {{"case", c.case_name}, {"metric", c.metric}, {"kind", to_string(c.kind)}, {"value", c.value},
                  {"enforced", c.enforced}, {"status", to_string(c.status)}, {"message", c.message}};
        if (c.limit) j["limit"] = *c.limit;
        if (c.baseline) j["baseline"] = *c.baseline;
        if (!c.change.empty()) j["change"] = c.change;
        if (c.comparison) {
            j["p"] = c.comparison->p;
            j["effect"] = c.comparison->effect;
        }
        out_checks.push_back(j);
    }
    return {{"budget", file.source},
            {"baseline", baseline_source.empty() ? json(nullptr) : json(baseline_source)},
            {"verdict", any_failed(checks) ? "fail" : "pass"},
            {"enforce", enforce},
            {"repeats", file.repeats},
            {"comparison", {{"test", "Mann-Whitney U, two-sided"}, {"alpha", file.comparison.alpha},
                            {"min_effect", file.comparison.min_effect}, {"counter_tolerance", file.counter_tolerance}}},
            {"cases", out_cases},
            {"checks", out_checks}};
}

std::string junit_xml(const std::vector<Check>& checks) {
    std::map<std::string, std::vector<const Check*>> by_case;
    std::vector<std::string> order;
    for (const Check& c : checks) {
        if (!by_case.count(c.case_name)) order.push_back(c.case_name);
        by_case[c.case_name].push_back(&c);
    }
    auto count = [](const std::vector<const Check*>& list, CheckStatus s) {
        return std::count_if(list.begin(), list.end(), [s](const Check* c) { return c->status == s; });
    };
    std::vector<const Check*> all;
    for (const Check& c : checks) all.push_back(&c);
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    xml += "<testsuites name=\"parallax budget\" tests=\"" + std::to_string(checks.size()) + "\" failures=\"" +
           std::to_string(count(all, CheckStatus::Fail)) + "\" errors=\"0\" skipped=\"" +
           std::to_string(count(all, CheckStatus::Noted)) + "\">\n";
    for (const std::string& name : order) {
        const auto& list = by_case[name];
        xml += "  <testsuite name=\"" + xml_escape(name) + "\" tests=\"" + std::to_string(list.size()) +
               "\" failures=\"" + std::to_string(count(list, CheckStatus::Fail)) + "\" errors=\"0\" skipped=\"" +
               std::to_string(count(list, CheckStatus::Noted)) + "\">\n";
        for (const Check* c : list) {
            std::string detail = "value " + format_value(c->value);
            if (c->limit) detail += ", limit " + format_value(*c->limit);
            if (c->baseline) detail += ", baseline " + format_value(*c->baseline) + " (" + c->change + ")";
            if (c->comparison) detail += ", p " + format_value(c->comparison->p);
            xml += "    <testcase classname=\"budget." + xml_escape(name) + "\" name=\"" + xml_escape(c->metric) +
                   "\" time=\"0\">\n";
            if (c->status == CheckStatus::Fail)
                xml += "      <failure message=\"" + xml_escape(c->message) + "\" type=\"" +
                       (c->metric.rfind("baseline.", 0) == 0 ? "regressed" : "over budget") + "\">" +
                       xml_escape(detail) + "</failure>\n";
            if (c->status == CheckStatus::Noted) xml += "      <skipped message=\"" + xml_escape(c->message) + "\"/>\n";
            xml += "      <system-out>" + xml_escape(detail) + "</system-out>\n";
            xml += "    </testcase>\n";
        }
        xml += "  </testsuite>\n";
    }
    xml += "</testsuites>\n";
    return xml;
}

std::string markdown_table(const std::vector<Check>& checks) {
    std::string md = "| case | metric | value | limit | baseline | result |\n|---|---|---:|---:|---:|---|\n";
    for (const Check& c : checks) {
        std::string base = c.baseline ? format_value(*c.baseline) + " (" + c.change : "";
        if (c.comparison) base += ", p " + format_value(c.comparison->p);
        if (c.baseline) base += ")";
        const std::string result = c.status == CheckStatus::Pass   ? "pass"
                                   : c.status == CheckStatus::Fail ? "**FAIL**: " + c.message
                                                                   : "noted: " + c.message;
        md += "| " + c.case_name + " | " + c.metric + " | " + format_value(c.value) + " | " +
              (c.limit ? format_value(*c.limit) : "") + " | " + base + " | " + result + " |\n";
    }
    return md;
}

}  // namespace parallax
