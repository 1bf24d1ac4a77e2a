#include "runtime/frame/frame_spool.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace parallax {
namespace {

// Fields in a fixed order, each as its native bytes: the file is read back by the same
// process, never exchanged, so no portable encoding is needed.
class Writer {
public:
    template <typename T>
    void put(const T& value) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
        buffer_.insert(buffer_.end(), bytes, bytes + sizeof(T));
    }
    const std::vector<unsigned char>& bytes() const { return buffer_; }

private:
    std::vector<unsigned char> buffer_;
};

class Reader {
public:
    explicit Reader(std::FILE* file) : file_(file) {}
    template <typename T>
    T get() {
        T value{};
        if (std::fread(&value, sizeof(T), 1, file_) != 1) throw std::runtime_error("frame spool: truncated temporary file");
        return value;
    }

private:
    std::FILE* file_;
};

void put_record(Writer& w, const FrameRecord& f) {
    for (int64_t v : {f.index, f.wake_ns, f.pose_sample_ns, f.render_begin_ns, f.ready_ns,
                      f.predicted_display_ns, f.display_ns, f.vsync_ns})
        w.put(v);
    for (double v : {f.cpu_ms, f.gpu_ms, f.frame_ms, f.margin_ms, f.resolution_scale,
                     f.prediction_error_deg, f.display_error_deg, f.timewarp_deg})
        w.put(v);
    w.put(static_cast<uint8_t>(f.missed));
    w.put(static_cast<int32_t>(f.divisor));
    w.put(static_cast<int32_t>(f.quality_level));
    w.put(static_cast<uint8_t>(f.shown_orientation.has_value()));
    if (f.shown_orientation) w.put(*f.shown_orientation);
    w.put(static_cast<uint8_t>(f.exposure.has_value()));
    if (f.exposure) {
        w.put(f.exposure->frame_luminance);
        w.put(f.exposure->adapted_luminance);
    }
}

FrameRecord get_record(Reader& r, const std::vector<std::string>& pass_names) {
    FrameRecord f;
    for (int64_t* v : {&f.index, &f.wake_ns, &f.pose_sample_ns, &f.render_begin_ns, &f.ready_ns,
                       &f.predicted_display_ns, &f.display_ns, &f.vsync_ns})
        *v = r.get<int64_t>();
    for (double* v : {&f.cpu_ms, &f.gpu_ms, &f.frame_ms, &f.margin_ms, &f.resolution_scale,
                      &f.prediction_error_deg, &f.display_error_deg, &f.timewarp_deg})
        *v = r.get<double>();
    f.missed = r.get<uint8_t>() != 0;
    f.divisor = r.get<int32_t>();
    f.quality_level = r.get<int32_t>();
    if (r.get<uint8_t>()) f.shown_orientation = r.get<std::array<double, 4>>();
    if (r.get<uint8_t>()) {
        FrameExposure e;
        e.frame_luminance = r.get<double>();
        e.adapted_luminance = r.get<double>();
        f.exposure = e;
    }
    const auto passes = r.get<uint32_t>();
    f.gpu_passes.resize(passes);
    for (GpuPassSlice& p : f.gpu_passes) {
        const auto id = r.get<uint32_t>();
        if (id >= pass_names.size()) throw std::runtime_error("frame spool: bad pass index");
        p.pass = pass_names[id];
        p.submit = r.get<int32_t>();
        p.begin_ns = r.get<int64_t>();
        p.end_ns = r.get<int64_t>();
    }
    return f;
}

}  // namespace

FrameSpool::FrameSpool() : file_(std::tmpfile()) {
    if (!file_) throw std::runtime_error(std::string("frame spool: cannot create a temporary file: ") + std::strerror(errno));
}

uint32_t FrameSpool::pass_id(const std::string& pass) {
    const auto it = std::find(pass_names_.begin(), pass_names_.end(), pass);
    if (it != pass_names_.end()) return static_cast<uint32_t>(it - pass_names_.begin());
    pass_names_.push_back(pass);
    return static_cast<uint32_t>(pass_names_.size() - 1);
}

void FrameSpool::append(const FrameRecord& record) {
    Writer w;
    put_record(w, record);
    w.put(static_cast<uint32_t>(record.gpu_passes.size()));
    for (const GpuPassSlice& p : record.gpu_passes) {
        w.put(pass_id(p.pass));
        w.put(static_cast<int32_t>(p.submit));
        w.put(p.begin_ns);
        w.put(p.end_ns);
    }
    if (std::fseek(file_.get(), 0, SEEK_END) != 0 ||
        std::fwrite(w.bytes().data(), 1, w.bytes().size(), file_.get()) != w.bytes().size())
        throw std::runtime_error(std::string("frame spool: cannot write the temporary file: ") + std::strerror(errno));
    ++count_;
}

std::vector<FrameRecord> FrameSpool::read_all() const {
    std::vector<FrameRecord> records;
    records.reserve(static_cast<size_t>(count_));
    std::fflush(file_.get());
    std::rewind(file_.get());
    Reader reader(file_.get());
    for (int64_t i = 0; i < count_; ++i) records.push_back(get_record(reader, pass_names_));
    return records;
}

}  // namespace parallax
