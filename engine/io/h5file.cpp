// RAII layer over the HDF5 C API: handles closed on every path, HDF5's error stack silenced and
// turned into exceptions naming the file and the object, run files written under a tmp name and
// renamed at commit (docs/run-file.md).
#include "engine/io/h5file.hpp"

#include "engine/core/errors.hpp"

#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace gs::engine::io {

static_assert(std::is_same_v<hid_t, detail::H5Handle::Id>, "H5Handle::Id must be hid_t");
static_assert(std::is_same_v<herr_t, int>, "H5Handle::Closer must return herr_t");

namespace detail {

H5Handle::H5Handle(H5Handle&& other) noexcept
    : id_(std::exchange(other.id_, -1))
    , closer_(std::exchange(other.closer_, nullptr)) {}

H5Handle& H5Handle::operator=(H5Handle&& other) noexcept {
    if (this != &other) {
        close();
        id_ = std::exchange(other.id_, -1);
        closer_ = std::exchange(other.closer_, nullptr);
    }
    return *this;
}

namespace {
std::atomic<bool> g_close_failed{false};
} // namespace

int H5Handle::close() noexcept {
    int status = 0;
    if (id_ >= 0 && closer_ != nullptr) status = closer_(id_);
    if (status < 0) g_close_failed.store(true);
    id_ = -1;
    return status;
}

} // namespace detail

bool hdf5_close_failed() noexcept {
    return detail::g_close_failed.load();
}

namespace {

using detail::H5Handle;

// Chunks of large datasets hold about this many elements (256 kB of doubles: well inside the
// default 1 MB chunk cache).
constexpr std::size_t chunk_target = std::size_t{1} << 15;
constexpr std::size_t chunk_threshold = 4096;
constexpr unsigned deflate_level = 4;

// HDF5 prints its error stack to stderr by default; we report through exceptions instead. Before
// any other HDF5 call: no clean-up of the library at exit. HDF5 1.10 keeps a file whose close
// failed (a write refused by a full disk or a file size limit) in its table of open files, and
// its exit handler closes that half-closed file again and crashes (SIGSEGV in H5F__close_cb):
// every file this program writes is closed and checked explicitly (commit, or the writer's
// destructor discarding its tmp file), and a reader's file is read-only, so nothing is left that
// the exit handler would need to flush.
void silence_hdf5_errors() {
    static const bool silenced = [] {
        H5dont_atexit();
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)silenced;
}

// HDF5's description of a failed system call ("file write failed: time = ..., filename = ...,
// errno = 28, error message = 'No space left on device', ...") shortened to "file write failed:
// No space left on device"; other descriptions are kept as they are.
std::string short_cause(const std::string& desc) {
    const std::string key = "error message = '";
    const std::size_t at = desc.find(key);
    if (at == std::string::npos) return desc;
    const std::size_t end = desc.find('\'', at + key.size());
    const std::size_t colon = desc.find(':');
    const std::string what = colon < at ? desc.substr(0, colon) : "system call failed";
    return what + ": " +
           desc.substr(at + key.size(),
                       end == std::string::npos ? std::string::npos : end - at - key.size());
}

// The most specific message on HDF5's error stack (the cause of the last failed call), which is
// then cleared. Must be called before any other HDF5 call, as each API call resets the stack.
std::string hdf5_cause() {
    std::string cause;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned n, const H5E_error2_t* err, void* out) -> herr_t {
            if (n == 0 && err != nullptr && err->desc != nullptr)
                *static_cast<std::string*>(out) = err->desc;
            return 0;
        },
        &cause);
    H5Eclear2(H5E_DEFAULT);
    return short_cause(cause);
}

std::string file_prefix(const std::string& file) {
    return "run file '" + file + "': ";
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
    throw std::runtime_error(file_prefix(file) + what);
}

// As fail(), after a failed HDF5 call: appends HDF5's own explanation.
[[noreturn]] void fail_h5(const std::string& file, const std::string& what) {
    const std::string cause = hdf5_cause();
    throw std::runtime_error(file_prefix(file) + what + (cause.empty() ? "" : " (" + cause + ")"));
}

H5Handle checked(hid_t id, H5Handle::Closer closer, const std::string& file,
                 const std::string& what) {
    if (id < 0) fail_h5(file, what);
    return H5Handle(id, closer);
}

void check(herr_t status, const std::string& file, const std::string& what) {
    if (status < 0) fail_h5(file, what);
}

// "/a//b/" and "a/b" both name /a/b: the non-empty components.
std::vector<std::string> split_path(const std::string& path) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    while (begin <= path.size()) {
        const std::size_t end = std::min(path.find('/', begin), path.size());
        if (end > begin) parts.push_back(path.substr(begin, end - begin));
        begin = end + 1;
    }
    return parts;
}

// The absolute path of the first depth components ("/" for none).
std::string join_path(const std::vector<std::string>& parts, std::size_t depth) {
    if (depth == 0) return "/";
    std::string out;
    for (std::size_t i = 0; i < depth; ++i)
        out += "/" + parts[i];
    return out;
}

std::string normalize(const std::string& path) {
    const auto parts = split_path(path);
    return join_path(parts, parts.size());
}

// H5Lexists fails rather than answering "no" when an intermediate part is missing, so the path is
// checked one link at a time; the last step also resolves soft links.
bool object_exists(hid_t loc, const std::vector<std::string>& parts) {
    for (std::size_t depth = 1; depth <= parts.size(); ++depth)
        if (H5Lexists(loc, join_path(parts, depth).c_str(), H5P_DEFAULT) <= 0) return false;
    if (parts.empty()) return true;
    return H5Oexists_by_name(loc, join_path(parts, parts.size()).c_str(), H5P_DEFAULT) > 0;
}

H5Handle vlen_string_type(const std::string& file) {
    H5Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, file, "cannot create string type");
    check(H5Tset_size(type.get(), H5T_VARIABLE), file, "cannot create string type");
    check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, "cannot create string type");
    return type;
}

// Locking guards against reading a file being written, but some shared file systems (NFS, Lustre)
// have none: use it where it works, ignore it where it is disabled.
void set_file_locking(hid_t fapl, const std::string& file) {
#if H5_VERSION_GE(1, 10, 7)
    check(H5Pset_file_locking(fapl, true, true), file, "cannot set file access properties");
#else
    (void)fapl;
    (void)file;
#endif
}

herr_t reclaim_vlen(hid_t type, hid_t space, void* buf) {
#if H5_VERSION_GE(1, 12, 0)
    return H5Treclaim(type, space, H5P_DEFAULT, buf);
#else
    return H5Dvlen_reclaim(type, space, H5P_DEFAULT, buf);
#endif
}

// The most a reader allocates for one dataset or attribute: half the physical memory (a larger
// one could not be held together with what the analysis derives from it), at least 64 MB.
std::size_t read_limit_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page = ::sysconf(_SC_PAGE_SIZE);
    constexpr std::size_t floor_bytes = std::size_t{64} << 20;
    if (pages <= 0 || page <= 0) return std::numeric_limits<std::size_t>::max() / 2;
    const auto half = static_cast<std::size_t>(pages) / 2 * static_cast<std::size_t>(page);
    return std::max(half, floor_bytes);
}

// A dataset or an attribute being read: the two differ only in the calls that get their space,
// their type and their data.
struct Source {
    hid_t id;
    bool is_attr;
    const std::string& file;
    std::string what; // "dataset '/a/b'" or "attribute 'n' of '/a'"

    H5Handle space() const {
        return checked(is_attr ? H5Aget_space(id) : H5Dget_space(id), H5Sclose, file,
                       "cannot get the shape of " + what);
    }
    H5Handle type() const {
        return checked(is_attr ? H5Aget_type(id) : H5Dget_type(id), H5Tclose, file,
                       "cannot get the type of " + what);
    }
    void read(hid_t mem_type, void* buf) const {
        const herr_t status = is_attr ? H5Aread(id, mem_type, buf)
                                      : H5Dread(id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
        check(status, file, "cannot read " + what);
    }
    // Shape (empty for a scalar) and element count (0 for a null space), checked: the rank
    // within HDF5's limit and the count equal to the product of the dimensions (no overflow).
    std::pair<std::vector<std::size_t>, std::size_t> shape() const {
        const H5Handle sp = space();
        const int rank = H5Sget_simple_extent_ndims(sp.get());
        if (rank < 0) fail_h5(file, "cannot get the shape of " + what);
        if (rank > H5S_MAX_RANK)
            fail(file, what + " has rank " + std::to_string(rank) + ", more than HDF5's " +
                           std::to_string(H5S_MAX_RANK));
        std::vector<hsize_t> h(static_cast<std::size_t>(rank));
        if (rank > 0)
            check(H5Sget_simple_extent_dims(sp.get(), h.data(), nullptr), file,
                  "cannot get the shape of " + what);
        const hssize_t n = H5Sget_simple_extent_npoints(sp.get());
        if (n < 0) fail_h5(file, "cannot get the shape of " + what);
        const H5S_class_t cls = H5Sget_simple_extent_type(sp.get());
        std::size_t product = 1;
        for (const hsize_t d : h) {
            if (d != 0 && product > std::numeric_limits<std::size_t>::max() / d)
                fail(file, what + ": its shape's element count overflows");
            product *= static_cast<std::size_t>(d);
        }
        const std::size_t expected = cls == H5S_NULL ? 0 : product;
        if (static_cast<std::size_t>(n) != expected)
            fail(file, what + ": " + std::to_string(n) + " elements, but its shape holds " +
                           std::to_string(expected));
        return {std::vector<std::size_t>(h.begin(), h.end()), static_cast<std::size_t>(n)};
    }
    // Refuses to allocate `count` elements of `bytes` each beyond read_limit_bytes(): a damaged or
    // crafted file may declare any extent.
    void check_size(std::size_t count, std::size_t bytes) const {
        const std::size_t limit = read_limit_bytes();
        if (bytes != 0 && count > limit / bytes)
            fail(file, what + " declares " + std::to_string(count) + " elements of " +
                           std::to_string(bytes) + " bytes, more than the " +
                           std::to_string(limit) +
                           " bytes (half the physical memory) a read may allocate");
    }
};

template <class T>
std::vector<T> read_numeric(const Source& src, hid_t mem_type, bool allow_float,
                            std::vector<std::size_t>* dims) {
    const H5T_class_t cls = H5Tget_class(src.type().get());
    const bool ok = cls == H5T_INTEGER || (allow_float && cls == H5T_FLOAT);
    if (!ok)
        fail(src.file, src.what + (allow_float ? " is not numeric" : " is not of an integer type"));
    auto [shape, n] = src.shape();
    src.check_size(n, sizeof(T));
    std::vector<T> out(n);
    if (n > 0) src.read(mem_type, out.data());
    if (dims != nullptr) *dims = std::move(shape);
    return out;
}

template <class T>
T read_scalar(const Source& src, hid_t mem_type, bool allow_float) {
    const auto values = read_numeric<T>(src, mem_type, allow_float, nullptr);
    if (values.size() != 1)
        fail(src.file,
             src.what + " holds " + std::to_string(values.size()) + " values, expected one");
    return values.front();
}

std::string read_text(const Source& src) {
    const H5Handle type = src.type();
    if (H5Tget_class(type.get()) != H5T_STRING) fail(src.file, src.what + " is not a string");
    if (src.shape().second != 1) fail(src.file, src.what + " is not a single string");
    const H5Handle mem = checked(H5Tget_native_type(type.get(), H5T_DIR_ASCEND), H5Tclose, src.file,
                                 "cannot get the type of " + src.what);
    const htri_t variable = H5Tis_variable_str(type.get());
    if (variable < 0) fail_h5(src.file, "cannot get the type of " + src.what);
    if (variable > 0) {
        const H5Handle space = src.space();
        char* text = nullptr;
        src.read(mem.get(), &text);
        // Free HDF5's buffer even if copying it throws.
        struct Reclaim {
            hid_t mem, space;
            char** text;
            ~Reclaim() { reclaim_vlen(mem, space, text); }
        } reclaim{mem.get(), space.get(), &text};
        return text != nullptr ? std::string(text) : std::string();
    }
    const std::size_t size = H5Tget_size(type.get());
    if (size == 0) fail_h5(src.file, "cannot get the type of " + src.what);
    src.check_size(1, size);
    std::string text(size, '\0');
    src.read(mem.get(), text.data());
    text.resize(std::min(text.find('\0'), text.size()));
    if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) text.erase(text.find_last_not_of(' ') + 1);
    return text;
}

// Chunk shape of about chunk_target elements: whole trailing rows, as many leading rows as fit.
std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& dims) {
    std::vector<hsize_t> chunk(dims);
    hsize_t trailing = 1; // elements in one chunk per unit of dimension i
    for (std::size_t i = dims.size(); i-- > 0;) {
        if (trailing * dims[i] <= chunk_target) {
            trailing *= dims[i];
            continue;
        }
        chunk[i] = std::max<hsize_t>(1, chunk_target / trailing);
        for (std::size_t j = 0; j < i; ++j)
            chunk[j] = 1;
        break;
    }
    return chunk;
}

} // namespace

RunFileWriter::RunFileWriter(std::string final_path)
    : final_path_(std::move(final_path))
    , tmp_path_(final_path_ + ".tmp") {
    silence_hdf5_errors();
    if (final_path_.empty()) throw std::runtime_error("RunFileWriter: empty run file path");
    const std::string& f = tmp_path_;
    // The file creation list also governs the root group; gcpl_ every group made later.
    const H5Handle fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, f, "cannot create file");
    check(H5Pset_obj_track_times(fcpl.get(), false), f, "cannot create file");
    gcpl_ = checked(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, f, "cannot create file");
    check(H5Pset_obj_track_times(gcpl_.get(), false), f, "cannot create file");
    const H5Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, f, "cannot create file");
    // Strong close: H5Fclose really closes the file before commit() renames it.
    check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), f, "cannot create file");
    set_file_locking(fapl.get(), f);
    file_ = checked(H5Fcreate(f.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, f,
                    "cannot create file");
}

RunFileWriter::~RunFileWriter() {
    file_.close();
    if (!committed_) {
        std::error_code ec;
        std::filesystem::remove(tmp_path_, ec);
    }
}

std::int64_t RunFileWriter::require_open(const std::string& what) const {
    if (!file_.valid()) fail(tmp_path_, "cannot " + what + ": the writer is closed");
    return file_.get();
}

void RunFileWriter::ensure_groups(const std::vector<std::string>& parts, std::size_t depth) {
    const hid_t file = file_.get();
    for (std::size_t d = 1; d <= depth; ++d) {
        const std::string group = join_path(parts, d);
        const htri_t exists = H5Lexists(file, group.c_str(), H5P_DEFAULT);
        if (exists < 0) fail_h5(tmp_path_, "cannot look up '" + group + "'");
        if (exists > 0) {
            const H5Handle obj = checked(H5Oopen(file, group.c_str(), H5P_DEFAULT), H5Oclose,
                                         tmp_path_, "cannot open '" + group + "'");
            if (H5Iget_type(obj.get()) != H5I_GROUP)
                fail(tmp_path_, "'" + group + "' exists and is not a group");
            continue;
        }
        // Created one level at a time: HDF5's own intermediate groups would track times.
        checked(H5Gcreate2(file, group.c_str(), H5P_DEFAULT, gcpl_.get(), H5P_DEFAULT), H5Gclose,
                tmp_path_, "cannot create group '" + group + "'");
    }
}

void RunFileWriter::create_group(const std::string& path) {
    require_open("create group '" + path + "'");
    const auto parts = split_path(path);
    ensure_groups(parts, parts.size());
}

void RunFileWriter::write_numeric(const std::string& path, const void* data, std::size_t count,
                                  std::vector<std::size_t> dims, std::int64_t mem_type,
                                  std::int64_t file_type) {
    const auto parts = split_path(path);
    const std::string name = join_path(parts, parts.size());
    const hid_t file = require_open("write dataset '" + name + "'");
    if (parts.empty()) fail(tmp_path_, "cannot write a dataset at '/'");
    if (dims.empty()) dims = {count};
    if (dims.size() > H5S_MAX_RANK)
        fail(tmp_path_, "dataset '" + name + "' has too many dimensions");
    std::size_t product = 1;
    for (const std::size_t d : dims)
        product *= d;
    if (product != count)
        fail(tmp_path_, "dataset '" + name + "': shape holds " + std::to_string(product) +
                            " elements but " + std::to_string(count) + " were given");
    ensure_groups(parts, parts.size() - 1);
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0)
        fail(tmp_path_, "dataset '" + name + "' already exists");

    const std::vector<hsize_t> h(dims.begin(), dims.end());
    const std::string what = "cannot create dataset '" + name + "'";
    const H5Handle space = checked(H5Screate_simple(static_cast<int>(h.size()), h.data(), nullptr),
                                   H5Sclose, tmp_path_, what);
    const H5Handle dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, tmp_path_, what);
    check(H5Pset_obj_track_times(dcpl.get(), false), tmp_path_, what);
    if (count > chunk_threshold) {
        const auto chunk = chunk_shape(h);
        check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), tmp_path_,
              what);
        check(H5Pset_deflate(dcpl.get(), deflate_level), tmp_path_, what);
    }
    H5Handle dset = checked(H5Dcreate2(file, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                       dcpl.get(), H5P_DEFAULT),
                            H5Dclose, tmp_path_, what);
    if (count > 0)
        check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), tmp_path_,
              "cannot write dataset '" + name + "'");
    // Closing writes the dataset's buffered data: a full disk is often first seen here.
    check(dset.close(), tmp_path_, "cannot write dataset '" + name + "'");
}

void RunFileWriter::write(const std::string& path, std::span<const double> data,
                          std::vector<std::size_t> dims) {
    write_numeric(path, data.data(), data.size(), std::move(dims), H5T_NATIVE_DOUBLE,
                  H5T_IEEE_F64LE);
}

void RunFileWriter::write(const std::string& path, std::span<const std::int64_t> data,
                          std::vector<std::size_t> dims) {
    write_numeric(path, data.data(), data.size(), std::move(dims), H5T_NATIVE_INT64, H5T_STD_I64LE);
}

void RunFileWriter::write(const std::string& path, std::span<const std::int32_t> data,
                          std::vector<std::size_t> dims) {
    write_numeric(path, data.data(), data.size(), std::move(dims), H5T_NATIVE_INT32, H5T_STD_I32LE);
}

void RunFileWriter::write_string(const std::string& path, const std::string& text) {
    const auto parts = split_path(path);
    const std::string name = join_path(parts, parts.size());
    const hid_t file = require_open("write dataset '" + name + "'");
    if (parts.empty()) fail(tmp_path_, "cannot write a dataset at '/'");
    if (text.find('\0') != std::string::npos)
        fail(tmp_path_, "string dataset '" + name + "' contains a NUL character");
    ensure_groups(parts, parts.size() - 1);
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0)
        fail(tmp_path_, "dataset '" + name + "' already exists");

    const std::string what = "cannot create dataset '" + name + "'";
    const H5Handle type = vlen_string_type(tmp_path_);
    const H5Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, tmp_path_, what);
    const H5Handle dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, tmp_path_, what);
    check(H5Pset_obj_track_times(dcpl.get(), false), tmp_path_, what);
    H5Handle dset = checked(H5Dcreate2(file, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                       dcpl.get(), H5P_DEFAULT),
                            H5Dclose, tmp_path_, what);
    const char* ptr = text.c_str();
    check(H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &ptr), tmp_path_,
          "cannot write dataset '" + name + "'");
    check(dset.close(), tmp_path_, "cannot write dataset '" + name + "'");
}

void RunFileWriter::write_attr(const std::string& obj, const std::string& name,
                               std::int64_t file_type, std::int64_t mem_type, std::int64_t space,
                               const void* data) {
    const auto parts = split_path(obj);
    const std::string target = join_path(parts, parts.size());
    const std::string what = "attribute '" + name + "' of '" + target + "'";
    const hid_t file = require_open("write " + what);
    if (!object_exists(file, parts))
        fail(tmp_path_, "cannot write " + what + ": no such group or dataset");
    const H5Handle o = checked(H5Oopen(file, target.c_str(), H5P_DEFAULT), H5Oclose, tmp_path_,
                               "cannot open '" + target + "'");
    const htri_t exists = H5Aexists(o.get(), name.c_str());
    if (exists < 0) fail_h5(tmp_path_, "cannot look up " + what);
    if (exists > 0) check(H5Adelete(o.get(), name.c_str()), tmp_path_, "cannot replace " + what);
    H5Handle a =
        checked(H5Acreate2(o.get(), name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, tmp_path_, "cannot create " + what);
    check(H5Awrite(a.get(), mem_type, data), tmp_path_, "cannot write " + what);
    check(a.close(), tmp_path_, "cannot write " + what);
}

void RunFileWriter::attr(const std::string& obj, const std::string& name, double v) {
    const H5Handle space =
        checked(H5Screate(H5S_SCALAR), H5Sclose, tmp_path_, "cannot create attribute space");
    write_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), &v);
}

void RunFileWriter::attr(const std::string& obj, const std::string& name, std::int64_t v) {
    const H5Handle space =
        checked(H5Screate(H5S_SCALAR), H5Sclose, tmp_path_, "cannot create attribute space");
    write_attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(), &v);
}

void RunFileWriter::attr(const std::string& obj, const std::string& name, const std::string& v) {
    if (v.find('\0') != std::string::npos)
        fail(tmp_path_,
             "attribute '" + name + "' of '" + normalize(obj) + "' contains a NUL character");
    const H5Handle type = vlen_string_type(tmp_path_);
    const H5Handle space =
        checked(H5Screate(H5S_SCALAR), H5Sclose, tmp_path_, "cannot create attribute space");
    const char* ptr = v.c_str();
    write_attr(obj, name, type.get(), type.get(), space.get(), &ptr);
}

void RunFileWriter::attr(const std::string& obj, const std::string& name,
                         std::span<const double> v) {
    const hsize_t n = v.size();
    // A zero-length simple space is not allowed for attributes: an empty array is a null space.
    const H5Handle space = checked(n > 0 ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL),
                                   H5Sclose, tmp_path_, "cannot create attribute space");
    const double none = 0.0; // H5Awrite wants a buffer even for no elements
    write_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), n > 0 ? v.data() : &none);
}

void RunFileWriter::commit(const std::string& alt_path, const BeforeRename& before_rename) {
    const std::string& target = alt_path.empty() ? final_path_ : alt_path;
    const hid_t file = require_open("commit to '" + target + "'");
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), tmp_path_,
          "cannot flush (nothing is written under '" + target + "')");
    if (file_.close() < 0)
        fail_h5(tmp_path_, "cannot close (nothing is written under '" + target + "')");
    // Make the data durable before the rename makes them look complete.
    const int fd = ::open(tmp_path_.c_str(), O_RDONLY);
    if (fd < 0) fail(tmp_path_, std::string("cannot reopen for fsync: ") + std::strerror(errno));
    const int synced = ::fsync(fd);
    const int sync_errno = errno;
    ::close(fd);
    if (synced != 0 && sync_errno != EINVAL)
        fail(tmp_path_, std::string("cannot fsync: ") + std::strerror(sync_errno));
    if (before_rename) before_rename(tmp_path_, target);
    std::error_code ec;
    std::filesystem::rename(tmp_path_, target, ec);
    if (ec) fail(tmp_path_, "cannot rename to '" + target + "': " + ec.message());
    committed_ = true;
}

RunFileReader::RunFileReader(const std::string& path)
    : path_(path) {
    silence_hdf5_errors();
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) throw InputError(file_prefix(path) + "no such file");
    if (!std::filesystem::is_regular_file(status))
        throw InputError(file_prefix(path) + "not a regular file");
    const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
    if (is_hdf5 < 0) throw InputError(file_prefix(path) + "cannot be read (" + hdf5_cause() + ")");
    if (is_hdf5 == 0) throw InputError(file_prefix(path) + "not an HDF5 file");
    const H5Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "cannot open");
    set_file_locking(fapl.get(), path);
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
    if (id < 0) throw InputError(file_prefix(path) + "cannot open (" + hdf5_cause() + ")");
    file_ = H5Handle(id, H5Fclose);
}

bool RunFileReader::has(const std::string& path) const {
    return object_exists(file_.get(), split_path(path));
}

H5Handle RunFileReader::open_dataset(const std::string& normalized_path) const {
    if (!object_exists(file_.get(), split_path(normalized_path)))
        fail(path_, "no dataset '" + normalized_path + "'");
    return checked(H5Dopen2(file_.get(), normalized_path.c_str(), H5P_DEFAULT), H5Dclose, path_,
                   "cannot open dataset '" + normalized_path + "'");
}

H5Handle RunFileReader::open_attr(const std::string& obj, const std::string& name) const {
    const auto parts = split_path(obj);
    const std::string target = join_path(parts, parts.size());
    if (!object_exists(file_.get(), parts))
        fail(path_, "no group or dataset '" + target + "' (looking for attribute '" + name + "')");
    const H5Handle o = checked(H5Oopen(file_.get(), target.c_str(), H5P_DEFAULT), H5Oclose, path_,
                               "cannot open '" + target + "'");
    const htri_t exists = H5Aexists(o.get(), name.c_str());
    if (exists < 0) fail_h5(path_, "cannot look up attribute '" + name + "' of '" + target + "'");
    if (exists == 0) fail(path_, "no attribute '" + name + "' on '" + target + "'");
    return checked(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT), H5Aclose, path_,
                   "cannot open attribute '" + name + "' of '" + target + "'");
}

std::vector<double> RunFileReader::read_doubles(const std::string& path,
                                                std::vector<std::size_t>* dims) const {
    const std::string name = normalize(path);
    const H5Handle dset = open_dataset(name);
    return read_numeric<double>({dset.get(), false, path_, "dataset '" + name + "'"},
                                H5T_NATIVE_DOUBLE, true, dims);
}

std::vector<std::int64_t> RunFileReader::read_int64(const std::string& path,
                                                    std::vector<std::size_t>* dims) const {
    const std::string name = normalize(path);
    const H5Handle dset = open_dataset(name);
    return read_numeric<std::int64_t>({dset.get(), false, path_, "dataset '" + name + "'"},
                                      H5T_NATIVE_INT64, false, dims);
}

std::string RunFileReader::read_string(const std::string& path) const {
    const std::string name = normalize(path);
    const H5Handle dset = open_dataset(name);
    return read_text({dset.get(), false, path_, "dataset '" + name + "'"});
}

DatasetInfo RunFileReader::info(const std::string& path) const {
    const std::string name = normalize(path);
    const H5Handle dset = open_dataset(name);
    const Source src{dset.get(), false, path_, "dataset '" + name + "'"};
    DatasetInfo d;
    d.dims = src.shape().first;
    const H5Handle type = src.type();
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls == H5T_FLOAT)
        d.kind = 'f';
    else if (cls == H5T_INTEGER)
        d.kind = H5Tget_sign(type.get()) == H5T_SGN_NONE ? 'u' : 'i';
    else if (cls == H5T_STRING)
        d.kind = 's';
    d.bytes = H5Tget_size(type.get());
    return d;
}

bool RunFileReader::has_attr(const std::string& obj, const std::string& name) const {
    const auto parts = split_path(obj);
    if (!object_exists(file_.get(), parts)) return false;
    return H5Aexists_by_name(file_.get(), join_path(parts, parts.size()).c_str(), name.c_str(),
                             H5P_DEFAULT) > 0;
}

double RunFileReader::attr_double(const std::string& obj, const std::string& name) const {
    const H5Handle a = open_attr(obj, name);
    return read_scalar<double>(
        {a.get(), true, path_, "attribute '" + name + "' of '" + normalize(obj) + "'"},
        H5T_NATIVE_DOUBLE, true);
}

std::int64_t RunFileReader::attr_int(const std::string& obj, const std::string& name) const {
    const H5Handle a = open_attr(obj, name);
    return read_scalar<std::int64_t>(
        {a.get(), true, path_, "attribute '" + name + "' of '" + normalize(obj) + "'"},
        H5T_NATIVE_INT64, false);
}

std::string RunFileReader::attr_string(const std::string& obj, const std::string& name) const {
    const H5Handle a = open_attr(obj, name);
    return read_text(
        {a.get(), true, path_, "attribute '" + name + "' of '" + normalize(obj) + "'"});
}

std::vector<double> RunFileReader::attr_doubles(const std::string& obj,
                                                const std::string& name) const {
    const H5Handle a = open_attr(obj, name);
    return read_numeric<double>(
        {a.get(), true, path_, "attribute '" + name + "' of '" + normalize(obj) + "'"},
        H5T_NATIVE_DOUBLE, true, nullptr);
}

bool RunFileReader::is_group(const std::string& path) const {
    const auto parts = split_path(path);
    if (!object_exists(file_.get(), parts)) return false;
    const std::string name = join_path(parts, parts.size());
    const H5Handle o = checked(H5Oopen(file_.get(), name.c_str(), H5P_DEFAULT), H5Oclose, path_,
                               "cannot open object '" + name + "'");
    return H5Iget_type(o.get()) == H5I_GROUP;
}

std::vector<std::string> RunFileReader::list(const std::string& group) const {
    const auto parts = split_path(group);
    const std::string name = join_path(parts, parts.size());
    if (!object_exists(file_.get(), parts)) fail(path_, "no group '" + name + "'");
    const H5Handle g = checked(H5Gopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Gclose, path_,
                               "cannot open group '" + name + "'");
    std::vector<std::string> names;
    const herr_t status = H5Literate(
        g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t, const char* member, const H5L_info_t*, void* out) -> herr_t {
            try {
                static_cast<std::vector<std::string>*>(out)->emplace_back(member);
                return 0;
            } catch (...) {
                return -1; // no exception may cross the C library
            }
        },
        &names);
    check(status, path_, "cannot list group '" + name + "'");
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> RunFileReader::attr_names(const std::string& obj) const {
    const auto parts = split_path(obj);
    const std::string name = join_path(parts, parts.size());
    if (!object_exists(file_.get(), parts)) fail(path_, "no object '" + name + "'");
    const H5Handle o = checked(H5Oopen(file_.get(), name.c_str(), H5P_DEFAULT), H5Oclose, path_,
                               "cannot open object '" + name + "'");
    std::vector<std::string> names;
    const herr_t status = H5Aiterate2(
        o.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t, const char* attr, const H5A_info_t*, void* out) -> herr_t {
            try {
                static_cast<std::vector<std::string>*>(out)->emplace_back(attr);
                return 0;
            } catch (...) {
                return -1; // no exception may cross the C library
            }
        },
        &names);
    check(status, path_, "cannot list the attributes of '" + name + "'");
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace gs::engine::io
