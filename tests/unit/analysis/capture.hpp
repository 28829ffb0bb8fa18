// Test helpers: a scratch directory removed at the end, and capture of what is written to a file
// descriptor (stdout) while an object lives.
#pragma once

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::analysis::test {

class ScratchDir {
  public:
    explicit ScratchDir(const std::string& stem = "gs_analysis") {
        std::string pattern =
            (std::filesystem::temp_directory_path() / (stem + "_XXXXXX")).string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::string str() const { return path_.string(); }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Redirects stdout (C and C++ streams) into a temporary file while it lives; text() reads it.
class StdoutCapture {
  public:
    StdoutCapture()
        : dir_("gs_capture") {
        std::fflush(stdout);
        std::cout.flush();
        file_ = (dir_.path() / "out.txt").string();
        const int fd = ::open(file_.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
        saved_ = ::dup(1);
        ::dup2(fd, 1);
        ::close(fd);
    }
    ~StdoutCapture() { restore(); }
    StdoutCapture(const StdoutCapture&) = delete;
    StdoutCapture& operator=(const StdoutCapture&) = delete;
    std::string text() {
        restore();
        return read_file(file_);
    }

  private:
    void restore() {
        if (saved_ < 0) return;
        std::fflush(stdout);
        std::cout.flush();
        ::dup2(saved_, 1);
        ::close(saved_);
        saved_ = -1;
    }
    ScratchDir dir_;
    std::string file_;
    int saved_ = -1;
};

/// argv for the command entry points.
class Args {
  public:
    Args(std::initializer_list<std::string> a)
        : s_(a) {
        for (std::string& x : s_)
            p_.push_back(x.data());
    }
    int argc() { return static_cast<int>(p_.size()); }
    char** argv() { return p_.data(); }

  private:
    std::vector<std::string> s_;
    std::vector<char*> p_;
};

} // namespace gs::analysis::test
