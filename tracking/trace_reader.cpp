#include "tracking/trace_reader.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "base/input_error.hpp"
#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

constexpr std::array<std::string_view, 8> kPoseColumns = {"t_ns", "px", "py", "pz", "qx", "qy", "qz", "qw"};
constexpr std::array<std::string_view, 6> kImuColumns = {"gx", "gy", "gz", "ax", "ay", "az"};

struct Cursor {
    const std::string& name;
    size_t line = 0;

    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(name + ":" + std::to_string(line) + ": " + problem);
    }
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    size_t start = 0;
    while (true) {
        const size_t comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) return fields;
        start = comma + 1;
    }
}

// Returns the number of columns (8 or 14) the header announces.
size_t parse_header(std::string_view line, const Cursor& at) {
    const auto fields = split_fields(line);
    const std::string expected = "t_ns,px,py,pz,qx,qy,qz,qw[,gx,gy,gz,ax,ay,az]";
    if (fields.size() != kPoseColumns.size() && fields.size() != kPoseColumns.size() + kImuColumns.size())
        at.fail("expected header " + expected + ", got '" + std::string(line) + "'");
    for (size_t i = 0; i < fields.size(); ++i) {
        const std::string_view want = i < kPoseColumns.size() ? kPoseColumns[i] : kImuColumns[i - kPoseColumns.size()];
        if (fields[i] != want)
            at.fail("header column " + std::to_string(i + 1) + " is '" + std::string(fields[i]) + "', expected '" +
                    std::string(want) + "'");
    }
    return fields.size();
}

std::string_view column_name(size_t i) {
    return i < kPoseColumns.size() ? kPoseColumns[i] : kImuColumns[i - kPoseColumns.size()];
}

int64_t parse_time(std::string_view field, const Cursor& at) {
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (ec == std::errc::result_out_of_range) at.fail("column 't_ns': out of range: '" + std::string(field) + "'");
    if (ec != std::errc() || end != field.data() + field.size() || field.empty())
        at.fail("column 't_ns': not an integer nanosecond time: '" + std::string(field) + "'");
    return value;
}

double parse_number(std::string_view field, size_t column, const Cursor& at) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    const std::string where = "column '" + std::string(column_name(column)) + "': ";
    if (ec != std::errc() || end != field.data() + field.size() || field.empty())
        at.fail(where + "not a number: '" + std::string(field) + "'");
    if (!std::isfinite(value)) at.fail(where + "not finite: '" + std::string(field) + "'");
    return value;
}

glm::dquat checked_unit_quaternion(double x, double y, double z, double w, const Cursor& at) {
    const double norm = std::sqrt(x * x + y * y + z * z + w * w);
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
        std::ostringstream msg;
        msg << "quaternion norm " << norm << " is not unit length (tolerance " << kQuaternionNormTolerance << ")";
        at.fail(msg.str());
    }
    return glm::dquat(w / norm, x / norm, y / norm, z / norm);  // repair 1: normalise
}

class TraceParser {
public:
    explicit TraceParser(const std::string& name) : at_{name} {}

    void line(std::string_view text) {
        ++at_.line;
        const std::string_view t = trim(text);
        if (!t.empty() && t.front() == '#') {
            if (columns_ == 0) trace_.comments.emplace_back(trim(t.substr(1)));
            return;
        }
        if (t.empty()) return;  // blank lines carry nothing; tolerated like comments
        if (columns_ == 0) {
            columns_ = parse_header(t, at_);
            return;
        }
        sample(t);
    }

    void truncated_last_line() {
        ++at_.line;
        at_.fail("truncated last line (file does not end with a newline)");
    }

    Trace finish() {
        if (at_.line == 0) {
            at_.line = 1;  // an empty file still has a first line to point at
            at_.fail("empty file");
        }
        if (columns_ == 0) at_.fail("no header line t_ns,px,py,pz,qx,qy,qz,qw");
        if (trace_.samples.empty()) at_.fail("no samples after the header");
        return std::move(trace_);
    }

    size_t line_number() const { return at_.line; }

private:
    void sample(std::string_view t) {
        const auto fields = split_fields(t);
        if (fields.size() != columns_)
            at_.fail("expected " + std::to_string(columns_) + " fields, got " + std::to_string(fields.size()));
        PoseSample s;
        s.t_ns = parse_time(fields[0], at_);
        std::array<double, 13> v{};
        for (size_t i = 1; i < columns_; ++i) v[i - 1] = parse_number(fields[i], i, at_);
        if (!trace_.samples.empty() && s.t_ns <= trace_.samples.back().t_ns)
            at_.fail("t_ns " + std::to_string(s.t_ns) + " is not after the previous sample's " +
                     std::to_string(trace_.samples.back().t_ns) + " (timestamps must strictly increase)");
        s.pose.position = glm::dvec3(v[0], v[1], v[2]);
        s.pose.orientation = checked_unit_quaternion(v[3], v[4], v[5], v[6], at_);
        if (!trace_.samples.empty())  // repair 2: stay on the shorter arc across q -> -q
            s.pose.orientation = same_hemisphere(s.pose.orientation, trace_.samples.back().pose.orientation);
        trace_.samples.push_back(s);
        if (columns_ > kPoseColumns.size())
            trace_.imu.push_back(ImuReading{glm::dvec3(v[7], v[8], v[9]), glm::dvec3(v[10], v[11], v[12])});
    }

    Cursor at_;
    size_t columns_ = 0;
    Trace trace_;
};

}  // namespace

Trace parse_trace(const std::string& text, const std::string& name) {
    TraceParser parser(name);
    size_t start = 0;
    while (start < text.size()) {
        const size_t nl = text.find('\n', start);
        if (nl == std::string::npos) {
            // A writer that died mid-line leaves exactly this; never guess at the rest.
            parser.truncated_last_line();
        }
        parser.line(std::string_view(text).substr(start, nl - start));
        start = nl + 1;
    }
    return parser.finish();
}

Trace read_trace_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open trace file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return parse_trace(buffer.str(), path);
}

}  // namespace parallax
