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
#include <cstring>
#include <functional>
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
    /// A column of records of `width` doubles each (a contact part's per-contact state), written
    /// as elements of width * 8 bytes.
    void records(const char* name, const std::vector<double>& v, std::size_t width) {
        entry(name, width * sizeof(double), width ? v.size() / width : 0, v.data());
    }
    const std::string& bytes() const { return out_; }
    void clear() { out_.clear(); }

  private:
    void entry(const char* name, std::size_t size, std::size_t count, const void* data);
    std::string out_;
};

class StateReader;

/// One entry as StateReader meets it, before any of its bytes is copied: what a limit checks.
struct EntryView {
    const char* name;
    std::size_t size;          // bytes per element (already checked against the destination's)
    std::size_t count;         // elements (already checked to lie inside the payload)
    const unsigned char* data; // count * size bytes of the payload
};

/// Limits on what a checkpoint's entries hold beyond their names and element sizes (which
/// StateReader checks anyway): element counts, index ranges, flags, consistency with the scene's
/// set-up and with entries read before. A checksum only proves that a file is as its writer left
/// it; these checks make sure that no count or index from a file can take the engine out of its
/// arrays, whoever wrote the file. Checked as each entry is read, before anything is copied.
class CheckpointLimits {
  public:
    /// "" if the entry passes, else what is wrong with it. `r` gives the entries read before.
    using Check = std::function<std::string(const EntryView& e, const StateReader& r)>;
    /// Checks the entry `name`, or, if `name` ends in '*', every entry whose name starts with the
    /// rest. An entry may have several checks; all must pass.
    void add(std::string name, Check check);
    /// True if some check applies to the entry `name`.
    bool covers(const std::string& name) const;
    /// The first failure of the checks of e, or "".
    std::string check(const EntryView& e, const StateReader& r) const;

  private:
    std::vector<std::pair<std::string, Check>> checks_;
};

/// Reads a payload written by StateWriter with the same sequence of calls; any mismatch (name,
/// element size, length) or any entry refused by the limits throws CheckpointCorrupt naming the
/// entry.
class StateReader {
  public:
    explicit StateReader(const std::string& payload, const CheckpointLimits* limits = nullptr)
        : in_(payload)
        , limits_(limits) {}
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
    /// A column written by StateWriter::records: elements of width * 8 bytes.
    void records(const char* name, std::vector<double>& v, std::size_t width) {
        const std::size_t n = entry(name, width * sizeof(double));
        v.resize(n * width);
        take(v.data(), n * width * sizeof(double));
    }
    /// Throws CheckpointCorrupt unless the whole payload was read.
    void finish() const;

    /// The element count of the entry `name` read so far, or nullopt.
    std::optional<std::size_t> count_of(const std::string& name) const;
    /// The value of the one-element entry `name` read so far (its element size must be
    /// sizeof(T)), or nullopt.
    template <class T>
    std::optional<T> value_of(const std::string& name) const {
        static_assert(std::is_trivially_copyable_v<T>);
        const Seen* s = seen(name);
        if (s == nullptr || s->count != 1 || s->size != sizeof(T)) return std::nullopt;
        T v;
        std::memcpy(&v, in_.data() + s->at, sizeof(T));
        return v;
    }
    /// Entries read that no check of the limits covers (empty without limits).
    const std::vector<std::string>& unchecked() const { return unchecked_; }

  private:
    struct Seen {
        std::string name;
        std::size_t size, count, at; // at: offset of the elements in the payload
    };
    const Seen* seen(const std::string& name) const;
    std::size_t entry(const char* name, std::size_t size);
    void take(void* dst, std::size_t n);
    [[noreturn]] void bad(const char* name, const std::string& what) const;
    const std::string& in_;
    const CheckpointLimits* limits_;
    std::size_t at_ = 0;
    std::vector<Seen> seen_;
    std::vector<std::string> unchecked_;
};

/// What the limits of a run's checkpoint are derived from: the scene's set-up, as built before
/// the checkpoint is read (engine/run/simulation.cpp).
struct RunCheckpointShape {
    std::size_t n = 0, ng = 0; // particles, grains
    bool rotation = false;     // the integrator's angular columns exist
    bool history = false;      // the law keeps a per-contact history (neighbour lists)
    long cycles = 0;           // transient + averaged cycles
    int nx = 0, ny = 0;        // the field's grid
    int block_intervals = 1;   // snapshot intervals per field block
    long max_intervals = 0;    // averaged cycles * snapshots per cycle
};

/// The limits of a run's checkpoint (the entries of engine/run/simulation.cpp's run_state):
/// particle columns of n (wall offsets n - ng) elements, grain columns (neighbour build
/// positions, integrator columns, the field's previous snapshot) of ng; particle ids and the
/// overflow list in [0, n); pair lists with i a grain, j a grain (grain pairs) or a wall particle
/// (wall pairs), at most ng (ng - 1) / 2 and ng (n - ng) pairs, their columns and contact histories
/// as long as their i column (histories empty for a law without one); pair keys of ids in [0, n);
/// flags 0 or 1; the field's grid as set up, its arrays of nx ny, (nx + 1) ny and nx (ny + 1)
/// values, its counters within the schedule, its block means those of `blocks_done` blocks; at most
/// cycles + 1 ledger rows and `cycles` frames of ng grains, every column as long as its time.
CheckpointLimits run_checkpoint_limits(const RunCheckpointShape& shape);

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

/// The largest checkpoint read_checkpoint reads: half the machine's physical memory (at least
/// 64 MB). Resuming holds the file's bytes and the state restored from them, each about the
/// file's size, at once: a larger file cannot be resumed from on this machine.
std::uint64_t checkpoint_size_limit();

/// Reads and verifies the checkpoint at path. Returns nothing if there is none; throws
/// InputError naming the path if it is not a regular file (a directory, a FIFO, a device: read
/// from none of them, so nothing blocks or reads without end); CheckpointCorrupt if it cannot be
/// opened or read, is larger than checkpoint_size_limit(), or its length, magic, byte order or
/// checksum is wrong, so the caller can start over; and InputError naming the file and what
/// differs if it is intact but was written by another model version or for another scene
/// (`expected`): never used then.
std::optional<LoadedCheckpoint> read_checkpoint(const std::string& path,
                                                const CheckpointId& expected);

} // namespace gs::engine::io
