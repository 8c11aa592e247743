// SPDX-License-Identifier: MIT
#include "replay/line_source.h"

#include <zlib.h>

#include <array>

namespace rc2d::replay {

struct LineSource::Impl {
    gzFile file = nullptr;
    std::array<char, 1 << 16> buf{};
};

LineSource::LineSource(const std::string& path) : impl_(std::make_unique<Impl>()) {
    // gzopen reads plain files transparently, so one code path serves .rcg and .rcg.gz.
    impl_->file = gzopen(path.c_str(), "rb");
    if (impl_->file == nullptr) {
        error_ = Error("cannot open file");
        return;
    }
    gzbuffer(impl_->file, 1 << 17);
}

LineSource::~LineSource() {
    if (impl_->file != nullptr) gzclose(impl_->file);
}

bool LineSource::next(std::string& line) {
    if (error_ || impl_->file == nullptr) return false;
    line.clear();
    bool got_any = false;
    // A show line is ~3.5 kB, but a line may exceed the buffer: gzgets returns pieces of it.
    while (true) {
        char* r = gzgets(impl_->file, impl_->buf.data(), static_cast<int>(impl_->buf.size()));
        if (r == nullptr) break;
        got_any = true;
        line.append(r);
        if (!line.empty() && line.back() == '\n') break;
    }
    const bool complete = !line.empty() && line.back() == '\n';
    if (!complete) {
        // Only an unfinished line can be cut by a stream error; zlib may flag the error while
        // still handing out the complete lines decoded before it.
        int errnum = Z_OK;
        const char* msg = gzerror(impl_->file, &errnum);
        if (errnum != Z_OK && errnum != Z_STREAM_END) {
            // Z_BUF_ERROR: the compressed stream ended in the middle (a truncated .gz).
            const std::string what = errnum == Z_BUF_ERROR
                                         ? "truncated gzip stream"
                                         : std::string("gzip read error: ") + msg;
            // The partial line before the error is not trustworthy: drop it.
            error_ = Error::atLine(line_no_ + 1, what + " (input ends inside this line)");
            return false;
        }
    }
    if (!got_any) return false;
    if (!line.empty() && line.back() == '\n') line.pop_back();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_no_;
    return true;
}

}  // namespace rc2d::replay
