// The output files of `study show` and `study export` (docs/viewing.md): written so that a failed
// write (a full disk, /dev/full, an unwritable folder) is an error naming the file, never a
// "wrote ..." with a truncated, partial or empty file left as if complete.
#pragma once

#include <fstream>
#include <string>

namespace gs::analysis {

/// One output file. A regular file (or a new one) is written as path + ".tmp" in its folder and
/// renamed at commit(); an existing file that is not regular (a device such as /dev/stdout or
/// /dev/full, a FIFO) is written in place. Every write, the flush and the close are checked.
/// Destroyed without commit(): the tmp file is removed.
class OutputFile {
  public:
    /// Throws gs::InputError naming path if it is a folder or cannot be created.
    explicit OutputFile(std::string path);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream() { return out_; }
    /// Flushes, closes and renames into place; throws gs::InputError naming the path (with the
    /// system's reason) if any write failed.
    void commit();

  private:
    [[noreturn]] void fail(const std::string& what);
    std::string path_, written_; // written_: the file actually open (path_ or its tmp)
    std::ofstream out_;
    bool in_place_ = false, done_ = false;
};

/// Copies the file src (a finished picture) to dst through an OutputFile.
void install_file(const std::string& src, const std::string& dst);

} // namespace gs::analysis
