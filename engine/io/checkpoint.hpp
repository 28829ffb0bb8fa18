// Checkpoint files of one run (schedule.checkpoint_every, docs/studies.md "Checkpoints"): the
// state of a run at a cycle boundary as a flat binary file beside the run's temporary file,
// written atomically (tmp + fsync + rename). Layout, all little-endian:
//
//   magic "GSCKPT01" | u32 format | u32 byte-order mark 0x01020304 | i64 model version
//   | u64 scene hash | i64 cycles done | u64 payload bytes | payload | u64 checksum
//
// The payload is a sequence of named entries (u16 name length, name, u32 element size,
// u64 element count, the elements' bytes), written and read by the same `state(a)` functions of
// the engine's objects, so that one list of members serves both directions. The checksum
// (FNV-1a, 64 bits) covers every byte before it. A binary format rather than HDF5: the state is
// raw columns of doubles and plain structs restored bit for bit, a truncated or damaged file is
// recognised by its length and checksum before anything is used, and reading one never prints
// the HDF5 library's error stack.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gs::engine::io {

/// "<out>.ckpt" beside the run file <out> (e.g. runs/<id>/run.h5.ckpt).
std::string checkpoint_path(const std::string& out_file);

/// FNV-1a 64-bit hash of bytes (the checkpoint's checksum and scene hash).
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ULL);

/// What a checkpoint belongs to.
struct CheckpointId {
    std::int64_t model_version = 0;
    std::uint64_t scene_hash = 0;
};

/// Serialises named values and columns into a byte string (the payload).
class StateWriter {
  public:
    template <class T>
    void operator()(const char* name, const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        entry(name, sizeof(T), 1, &v);
    }
    template <class T>
    void operator()(const char* name, const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        entry(name, sizeof(T), v.size(), v.data());
    }
    const std::string& bytes() const { return out_; }
    void clear() { out_.clear(); }

  private:
    void entry(const char* name, std::size_t size, std::size_t count, const void* data);
    std::string out_;
};

/// Reads a payload written by StateWriter with the same sequence of calls; any mismatch (name,
/// element size, length) throws CheckpointCorrupt.
class StateReader {
  public:
    explicit StateReader(const std::string& payload)
        : in_(payload) {}
    template <class T>
    void operator()(const char* name, T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::size_t n = entry(name, sizeof(T));
        if (n != 1) bad(name, "expected one value");
        take(&v, sizeof(T));
    }
    template <class T>
    void operator()(const char* name, std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::size_t n = entry(name, sizeof(T));
        v.resize(n);
        take(v.data(), n * sizeof(T));
    }
    /// Throws CheckpointCorrupt unless the whole payload was read.
    void finish() const;

  private:
    std::size_t entry(const char* name, std::size_t size);
    void take(void* dst, std::size_t n);
    [[noreturn]] void bad(const char* name, const std::string& what) const;
    const std::string& in_;
    std::size_t at_ = 0;
};

/// A checkpoint that cannot be trusted (truncated, damaged, or of another layout).
struct CheckpointCorrupt : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Writes the checkpoint atomically: path + ".tmp", fsync, rename to path. Throws
/// std::runtime_error naming the file on an I/O failure.
void write_checkpoint(const std::string& path, const CheckpointId& id, long cycles,
                      const std::string& payload);

struct LoadedCheckpoint {
    CheckpointId id;
    long cycles = 0;
    std::string payload;
};

/// Reads and verifies the checkpoint at path. Returns nothing if there is none; throws
/// CheckpointCorrupt (length, magic, byte order or checksum wrong) so the caller can start over,
/// and InputError naming the file and what differs if it is intact but was written by another
/// model version or for another scene (`expected`): never used then.
std::optional<LoadedCheckpoint> read_checkpoint(const std::string& path,
                                                const CheckpointId& expected);

} // namespace gs::engine::io
