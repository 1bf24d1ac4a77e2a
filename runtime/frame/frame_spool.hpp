#pragma once
// Frame records of a long run, kept on disk instead of in memory while the loop runs, so
// the process's memory stays flat however long the replay (the soak's < 1 % RSS growth,
// docs/testing.md): one FrameRecord with its GPU pass slices is ~0.7 KB, 60 MB in 30 min at
// 45 fps, which would hide any real leak. The file is an unlinked temporary (tmpfile):
// nothing is left behind when the process ends, however it ends.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "runtime/frame/frame_record.hpp"

namespace parallax {

class FrameSpool {
public:
    // Throws std::runtime_error when no temporary file can be made.
    FrameSpool();

    void append(const FrameRecord& record);
    int64_t size() const { return count_; }
    // Every record appended so far, in order (the report is built from them after the loop).
    std::vector<FrameRecord> read_all() const;

private:
    struct FileCloser {
        void operator()(std::FILE* f) const { std::fclose(f); }
    };
    uint32_t pass_id(const std::string& pass);

    std::unique_ptr<std::FILE, FileCloser> file_;
    // Pass names are few and repeat every frame: the file stores an index into this table.
    std::vector<std::string> pass_names_;
    int64_t count_ = 0;
};

}  // namespace parallax
