// RAII layer over the HDF5 C API for run files (docs/run-file.md): RunFileWriter writes one
// run file under "<final>.tmp" and renames it at commit(), so an incomplete file never carries the
// final name; RunFileReader gives read access to tests, the runner and the analysis.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace gs::engine::io {

namespace detail {

/// Owns one HDF5 identifier and closes it with the matching H5?close function. The types mirror
/// hid_t and herr_t (checked in h5file.cpp) so that this header does not include hdf5.h.
class H5Handle {
  public:
    using Id = std::int64_t;
    using Closer = int (*)(Id);

    H5Handle() = default;
    /// Takes ownership of id (a negative id means "none": nothing is closed).
    H5Handle(Id id, Closer closer)
        : id_(id)
        , closer_(closer) {}
    ~H5Handle() { close(); }
    H5Handle(const H5Handle&) = delete;
    H5Handle& operator=(const H5Handle&) = delete;
    H5Handle(H5Handle&& other) noexcept;
    H5Handle& operator=(H5Handle&& other) noexcept;

    Id get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    /// Closes the identifier now; returns the closer's status (0 when there was nothing to close).
    int close() noexcept;

  private:
    Id id_ = -1;
    Closer closer_ = nullptr;
};

} // namespace detail

/// True once an HDF5 close in this process has failed (a write refused by a full disk or a file
/// size limit). HDF5 1.10 then keeps the half-closed file in its table of open files and its
/// termination closes it again and crashes (SIGSEGV in H5F__close_cb). H5dont_atexit() keeps
/// the C library's exit handler from running, but the C++ library's static destructor (loaded
/// with OpenTURNS) still calls H5close(): a program that saw such a failure ends with
/// std::_Exit after flushing its output (study/cli/main.cpp, tests/main.cpp).
bool hdf5_close_failed() noexcept;

/// Writes one run file atomically. Everything goes to "<final>.tmp" (created with H5F_ACC_TRUNC, so
/// a stale tmp file from a killed run is overwritten); commit() flushes, closes, fsyncs and renames
/// it to the final path. A writer destroyed without commit() removes the tmp file, so a killed or
/// failed run never leaves a file that looks complete, and an existing final file is untouched
/// until commit() replaces it. Object time tracking is disabled: the same data give the same bytes.
/// Paths are absolute or relative to the root ("a/b" is "/a/b"). Every failure throws
/// std::runtime_error naming the file and the object path.
class RunFileWriter {
  public:
    /// Creates final_path + ".tmp". The directory must exist.
    explicit RunFileWriter(std::string final_path);
    /// Closes the file and removes the tmp file unless commit() succeeded. Never throws.
    ~RunFileWriter();
    RunFileWriter(const RunFileWriter&) = delete;
    RunFileWriter& operator=(const RunFileWriter&) = delete;
    RunFileWriter(RunFileWriter&&) = delete;
    RunFileWriter& operator=(RunFileWriter&&) = delete;

    /// Creates the group and any missing parents ("/a/b/c"); an existing group is left as it is.
    void create_group(const std::string& path);

    /// Writes a new dataset of shape dims (row-major; empty dims means 1-D of data.size()); the
    /// product of dims must equal data.size(). Missing parent groups are created. Datasets larger
    /// than 4096 elements are chunked and deflate(4)-compressed. An existing dataset is an error.
    void write(const std::string& path, std::span<const double> data,
               std::vector<std::size_t> dims);
    /// As write(double), stored as 64-bit little-endian integers.
    void write(const std::string& path, std::span<const std::int64_t> data,
               std::vector<std::size_t> dims);
    /// As write(double), stored as 32-bit little-endian integers.
    void write(const std::string& path, std::span<const std::int32_t> data,
               std::vector<std::size_t> dims);
    /// Writes a scalar variable-length UTF-8 string dataset (text must not contain '\0').
    void write_string(const std::string& path, const std::string& text);

    /// Sets a scalar double attribute on an existing group or dataset (replacing one of that name).
    void attr(const std::string& obj, const std::string& name, double v);
    /// Sets a scalar 64-bit integer attribute.
    void attr(const std::string& obj, const std::string& name, std::int64_t v);
    /// Sets a scalar variable-length UTF-8 string attribute.
    void attr(const std::string& obj, const std::string& name, const std::string& v);
    /// Sets a 1-D double array attribute (attributes are meant to be small: under 64 kB).
    void attr(const std::string& obj, const std::string& name, std::span<const double> v);

    /// Flushes, closes and renames the tmp file to the final path, or to alt_path if not empty (to
    /// keep a failed run's data under another name such as run.failed.h5); an existing file of
    /// that name is replaced. Afterwards the writer is closed: further calls throw.
    /// before_rename, if given, is called with (tmp path, target path) once the tmp file is closed
    /// and durable, before the rename: files derived from the run file (its XDMF sidecar) are put
    /// in place there, so the rename stays the one step that makes the result look complete.
    using BeforeRename = std::function<void(const std::string& tmp, const std::string& target)>;
    void commit(const std::string& alt_path = "", const BeforeRename& before_rename = {});

    /// The temporary path the data are written to: final path + ".tmp".
    const std::string& tmp_path() const { return tmp_path_; }
    /// The path the file gets at commit() without an alt_path.
    const std::string& final_path() const { return final_path_; }

  private:
    std::int64_t require_open(const std::string& what) const;
    void ensure_groups(const std::vector<std::string>& parts, std::size_t depth);
    void write_numeric(const std::string& path, const void* data, std::size_t count,
                       std::vector<std::size_t> dims, std::int64_t mem_type,
                       std::int64_t file_type);
    void write_attr(const std::string& obj, const std::string& name, std::int64_t file_type,
                    std::int64_t mem_type, std::int64_t space, const void* data);

    std::string final_path_;
    std::string tmp_path_;
    detail::H5Handle file_;
    detail::H5Handle gcpl_; // group creation: no time tracking
    bool committed_ = false;
};

/// Shape and element type of a dataset (DatasetInfo::kind: 'f' floating point, 'i' signed
/// integer, 'u' unsigned integer, 's' string, '?' anything else; bytes: the element size).
struct DatasetInfo {
    std::vector<std::size_t> dims; // empty: scalar
    char kind = '?';
    std::size_t bytes = 0;
};

/// Read-only access to a run file. Paths are absolute or relative to the root. Failures throw
/// std::runtime_error naming the file and the object path.
class RunFileReader {
  public:
    /// Opens path read-only; throws gs::InputError naming the path if it is missing or not a
    /// readable HDF5 file.
    explicit RunFileReader(const std::string& path);
    RunFileReader(const RunFileReader&) = delete;
    RunFileReader& operator=(const RunFileReader&) = delete;
    RunFileReader(RunFileReader&&) noexcept = default;
    RunFileReader& operator=(RunFileReader&&) noexcept = default;

    /// True if a group or dataset exists at path (false if any part of the path is missing).
    bool has(const std::string& path) const;
    /// Reads a numeric dataset (integers are converted); dims receives its shape (empty: scalar).
    std::vector<double> read_doubles(const std::string& path,
                                     std::vector<std::size_t>* dims = nullptr) const;
    /// Reads an integer dataset of any width (int32 is converted); floating point is an error.
    std::vector<std::int64_t> read_int64(const std::string& path,
                                         std::vector<std::size_t>* dims = nullptr) const;
    /// Reads a scalar string dataset (variable or fixed length).
    std::string read_string(const std::string& path) const;
    /// The shape and element type of a dataset, without reading its data.
    DatasetInfo info(const std::string& path) const;

    /// True if the group or dataset obj exists and has an attribute called name.
    bool has_attr(const std::string& obj, const std::string& name) const;
    /// Reads a scalar numeric attribute (integer attributes are converted).
    double attr_double(const std::string& obj, const std::string& name) const;
    /// Reads a scalar integer attribute; floating point is an error.
    std::int64_t attr_int(const std::string& obj, const std::string& name) const;
    /// Reads a scalar string attribute (variable or fixed length).
    std::string attr_string(const std::string& obj, const std::string& name) const;
    /// Reads a numeric attribute of any shape as a flat array (a scalar gives one element).
    std::vector<double> attr_doubles(const std::string& obj, const std::string& name) const;

    /// Names of the members of group, sorted.
    std::vector<std::string> list(const std::string& group) const;
    /// Names of the attributes of the group or dataset obj, sorted.
    std::vector<std::string> attr_names(const std::string& obj) const;
    /// True if path names a group (false for a dataset or a missing path).
    bool is_group(const std::string& path) const;

    /// The path the reader was opened with.
    const std::string& path() const { return path_; }

  private:
    detail::H5Handle open_dataset(const std::string& normalized_path) const;
    detail::H5Handle open_attr(const std::string& obj, const std::string& name) const;

    std::string path_;
    detail::H5Handle file_;
};

} // namespace gs::engine::io
