// Checked output files (see output.hpp).
#include "analysis/view/output.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "engine/core/errors.hpp"
#include "engine/io/layout.hpp"

namespace gs::analysis {

namespace fs = std::filesystem;

OutputFile::OutputFile(std::string path)
    : path_(std::move(path)) {
    std::error_code ec;
    const fs::file_status st = fs::status(path_, ec);
    if (fs::is_directory(st)) throw InputError(path_ + ": is a folder, expected a file name");
    in_place_ = fs::exists(st) && !fs::is_regular_file(st);
    written_ = in_place_ ? path_ : path_ + engine::layout::kTmpSuffix;
    errno = 0;
    out_.open(written_, std::ios::binary | std::ios::trunc);
    if (!out_) {
        const std::string why = errno ? std::strerror(errno) : "cannot open";
        throw InputError(path_ + ": cannot write (" + why + ")");
    }
    // errno is read when a write is found to have failed (the first failed write sets it; the
    // stream makes no system call after that).
    errno = 0;
}

OutputFile::~OutputFile() {
    if (done_ || in_place_) return;
    out_.close();
    std::error_code ec;
    fs::remove(written_, ec);
}

void OutputFile::fail(const std::string& what) {
    const int e = errno;
    out_.close();
    std::error_code ec;
    if (!in_place_) fs::remove(written_, ec);
    done_ = true;
    throw InputError(path_ + ": " + what + " (" + (e ? std::strerror(e) : "write error") + ")");
}

void OutputFile::commit() {
    if (!out_ || !out_.flush()) fail("cannot write");
    out_.close();
    if (!out_) fail("cannot write");
    if (!in_place_) {
        std::error_code ec;
        fs::rename(written_, path_, ec);
        if (ec) {
            errno = ec.value();
            fail("cannot move the finished file into place");
        }
    }
    done_ = true;
}

void install_file(const std::string& src, const std::string& dst) {
    std::ifstream in(src, std::ios::binary);
    if (!in) throw InputError(src + ": cannot read the picture gnuplot wrote");
    OutputFile out(dst);
    // write() in chunks: each short write sets badbit (`<< rdbuf()` stops silently after a
    // partial copy).
    char buf[1 << 16];
    while (in) {
        in.read(buf, sizeof buf);
        if (in.gcount() > 0 && !out.stream().write(buf, in.gcount())) break;
    }
    if (in.bad()) throw InputError(src + ": cannot read the picture gnuplot wrote");
    out.commit();
}

} // namespace gs::analysis
