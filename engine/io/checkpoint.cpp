// Checkpoint files (see checkpoint.hpp).
#include "engine/io/checkpoint.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string_view>
#include <utility>

#include "engine/core/errors.hpp"

namespace gs::engine::io {

namespace {

constexpr char kMagic[8] = {'G', 'S', 'C', 'K', 'P', 'T', '0', '1'};
constexpr std::uint32_t kFormat = 1;
constexpr std::uint32_t kByteOrder = 0x01020304;
// magic, format, byte order, model version, scene hash, cycles, payload bytes
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8 + 8 + 8;

template <class T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T get(const std::string& in, std::size_t at) {
    T v;
    std::memcpy(&v, in.data() + at, sizeof v);
    return v;
}

std::string hex(std::uint64_t v) {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

} // namespace

std::string checkpoint_path(const std::string& out_file) {
    return out_file + ".ckpt";
}

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
        h ^= b[k];
        h *= 0x100000001b3ULL;
    }
    return h;
}

void StateWriter::entry(const char* name, std::size_t size, std::size_t count, const void* data) {
    const auto len = static_cast<std::uint16_t>(std::strlen(name));
    put(out_, len);
    out_.append(name, len);
    put(out_, static_cast<std::uint32_t>(size));
    put(out_, static_cast<std::uint64_t>(count));
    if (count > 0) out_.append(static_cast<const char*>(data), size * count);
}

void StateReader::bad(const char* name, const std::string& what) const {
    throw CheckpointCorrupt(std::string("entry '") + name + "' at byte " + std::to_string(at_) +
                            ": " + what);
}

void CheckpointLimits::add(std::string name, Check check) {
    checks_.emplace_back(std::move(name), std::move(check));
}

namespace {

bool matches(const std::string& pattern, const std::string& name) {
    if (!pattern.empty() && pattern.back() == '*')
        return name.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0;
    return pattern == name;
}

} // namespace

bool CheckpointLimits::covers(const std::string& name) const {
    for (const auto& [pattern, check] : checks_)
        if (matches(pattern, name)) return true;
    return false;
}

std::string CheckpointLimits::check(const EntryView& e, const StateReader& r) const {
    for (const auto& [pattern, check] : checks_)
        if (matches(pattern, e.name))
            if (std::string why = check(e, r); !why.empty()) return why;
    return "";
}

const StateReader::Seen* StateReader::seen(const std::string& name) const {
    for (auto it = seen_.rbegin(); it != seen_.rend(); ++it)
        if (it->name == name) return &*it;
    return nullptr;
}

std::optional<std::size_t> StateReader::count_of(const std::string& name) const {
    const Seen* s = seen(name);
    if (s == nullptr) return std::nullopt;
    return s->count;
}

std::size_t StateReader::entry(const char* name, std::size_t size) {
    const std::size_t len = std::strlen(name);
    if (in_.size() - at_ < 2 + len + 4 + 8) bad(name, "the payload ends early");
    const auto got_len = get<std::uint16_t>(in_, at_);
    if (got_len != len || in_.compare(at_ + 2, len, name) != 0)
        bad(name, "found '" + in_.substr(at_ + 2, std::min<std::size_t>(got_len, 64)) + "' there");
    at_ += 2 + len;
    const auto got_size = get<std::uint32_t>(in_, at_);
    const auto count = get<std::uint64_t>(in_, at_ + 4);
    at_ += 12;
    if (got_size != size)
        bad(name,
            "element size " + std::to_string(got_size) + ", expected " + std::to_string(size));
    if (count > (in_.size() - at_) / size) bad(name, "the payload ends early");
    const auto n = static_cast<std::size_t>(count);
    if (limits_ != nullptr) {
        const EntryView e{name, size, n, reinterpret_cast<const unsigned char*>(in_.data() + at_)};
        if (const std::string why = limits_->check(e, *this); !why.empty()) bad(name, why);
        if (!limits_->covers(name)) unchecked_.emplace_back(name);
    }
    seen_.push_back({name, size, n, at_});
    return n;
}

void StateReader::take(void* dst, std::size_t n) {
    if (n > 0) std::memcpy(dst, in_.data() + at_, n);
    at_ += n;
}

void StateReader::finish() const {
    if (at_ != in_.size())
        throw CheckpointCorrupt(std::to_string(in_.size() - at_) +
                                " bytes left over after the last entry");
}

void write_checkpoint(const std::string& path, const CheckpointId& id, long cycles,
                      const std::string& payload) {
    std::string head;
    head.reserve(kHeaderBytes);
    head.append(kMagic, sizeof kMagic);
    put(head, kFormat);
    put(head, kByteOrder);
    put(head, id.model_version);
    put(head, id.scene_hash);
    put(head, static_cast<std::int64_t>(cycles));
    put(head, static_cast<std::uint64_t>(payload.size()));
    const std::uint64_t sum =
        fnv1a64(payload.data(), payload.size(), fnv1a64(head.data(), head.size()));
    const std::string tmp = path + ".tmp";
    auto fail = [&](const std::string& what) {
        const int err = errno;
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error("cannot write checkpoint " + tmp + ": " + what + ": " +
                                 std::strerror(err));
    };
    // Without blocking: a FIFO put at the tmp path fails the open (ENXIO) instead of waiting for
    // a reader; anything but a regular file is refused.
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC, 0644);
    if (fd < 0) fail("open");
    if (struct stat st{}; ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        errno = EINVAL;
        fail("not a regular file");
    }
    auto write_all = [&](const char* p, std::size_t n) {
        while (n > 0) {
            const ssize_t w = ::write(fd, p, n);
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) {
                ::close(fd);
                fail("write");
            }
            p += w;
            n -= static_cast<std::size_t>(w);
        }
    };
    write_all(head.data(), head.size());
    write_all(payload.data(), payload.size());
    write_all(reinterpret_cast<const char*>(&sum), sizeof sum);
    if (::fsync(fd) != 0) {
        ::close(fd);
        fail("fsync");
    }
    if (::close(fd) != 0) fail("close");
    if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename to " + path);
}

std::uint64_t checkpoint_size_limit() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page = ::sysconf(_SC_PAGE_SIZE);
    constexpr std::uint64_t floor_bytes = std::uint64_t{64} << 20;
    if (pages <= 0 || page <= 0) return std::numeric_limits<std::uint64_t>::max() / 4;
    return std::max(floor_bytes,
                    static_cast<std::uint64_t>(pages) / 2 * static_cast<std::uint64_t>(page));
}

namespace {

const char* file_type(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

/// Closes a descriptor on every path out of read_checkpoint.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

} // namespace

std::optional<LoadedCheckpoint> read_checkpoint(const std::string& path,
                                                const CheckpointId& expected) {
    // Opened without blocking (a FIFO would wait for a writer) and without following the file
    // type on trust: fstat on the open descriptor decides, so nothing can be swapped in between.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        if (err == ENOENT) return std::nullopt; // none (or a dangling link: replaced when written)
        if (err == ENXIO)                       // a socket or a FIFO's end nobody can open
            throw InputError(path + ": the checkpoint path is not a regular file (" +
                             std::strerror(err) + "): remove it to run");
        throw CheckpointCorrupt(std::string("cannot open it: ") + std::strerror(err));
    }
    const Fd guard{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        throw CheckpointCorrupt(std::string("cannot stat it: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode))
        throw InputError(path + ": the checkpoint path is " + file_type(st.st_mode) +
                         ", not a regular file; a checkpoint is only read from a regular file "
                         "(remove or rename it to run)");
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (const std::uint64_t limit = checkpoint_size_limit(); size > limit)
        throw CheckpointCorrupt(std::to_string(size) + " bytes, more than the " +
                                std::to_string(limit) +
                                " bytes (half the physical memory) a checkpoint may have here");
    // Exactly the size fstat gave: a file that grows meanwhile is not read on without bound.
    std::string all(static_cast<std::size_t>(size), '\0');
    std::size_t got = 0;
    while (got < all.size()) {
        const ssize_t r = ::read(fd, all.data() + got, all.size() - got);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) throw CheckpointCorrupt(std::string("cannot read it: ") + std::strerror(errno));
        if (r == 0) break;
        got += static_cast<std::size_t>(r);
    }
    all.resize(got);
    if (all.size() < kHeaderBytes + 8)
        throw CheckpointCorrupt("truncated: " + std::to_string(all.size()) +
                                " bytes, shorter than the header");
    if (std::memcmp(all.data(), kMagic, sizeof kMagic) != 0)
        throw CheckpointCorrupt("not a grainshake checkpoint (wrong magic bytes)");
    if (get<std::uint32_t>(all, 8) != kFormat)
        throw CheckpointCorrupt("checkpoint format " + std::to_string(get<std::uint32_t>(all, 8)) +
                                ", this build reads format " + std::to_string(kFormat));
    if (get<std::uint32_t>(all, 12) != kByteOrder)
        throw CheckpointCorrupt("written on a machine of another byte order");
    const auto payload = get<std::uint64_t>(all, 40);
    if (payload != all.size() - kHeaderBytes - 8)
        throw CheckpointCorrupt("truncated or extended: " + std::to_string(all.size()) +
                                " bytes, the header announces " +
                                std::to_string(payload + kHeaderBytes + 8));
    const std::size_t body = all.size() - 8;
    if (fnv1a64(all.data(), body) != get<std::uint64_t>(all, body))
        throw CheckpointCorrupt("checksum mismatch (the file is damaged)");
    LoadedCheckpoint c;
    c.id.model_version = get<std::int64_t>(all, 16);
    c.id.scene_hash = get<std::uint64_t>(all, 24);
    c.cycles = static_cast<long>(get<std::int64_t>(all, 32));
    if (c.id.model_version != expected.model_version)
        throw InputError(path + ": checkpoint written by model version " +
                         std::to_string(c.id.model_version) + ", this build is model version " +
                         std::to_string(expected.model_version) +
                         ": refusing to resume from it; remove it to start the run over");
    if (c.id.scene_hash != expected.scene_hash)
        throw InputError(path + ": checkpoint of another scene (canonical scene hash " +
                         hex(c.id.scene_hash) + ", this run's is " + hex(expected.scene_hash) +
                         "): refusing to resume from it; remove it to start the run over");
    all.resize(body);
    all.erase(0, kHeaderBytes);
    c.payload = std::move(all);
    return c;
}

// --- the limits of a run's checkpoint --------------------------------------------------------

namespace {

using Check = CheckpointLimits::Check;

std::string num(std::uint64_t v) {
    return std::to_string(v);
}

/// Exactly n elements.
Check count_is(std::size_t n) {
    return [n](const EntryView& e, const StateReader&) {
        return e.count == n ? std::string() : num(e.count) + " elements, expected " + num(n);
    };
}

/// n or m elements (e.g. a column that is empty until first used).
Check count_either(std::size_t n, std::size_t m) {
    return [n, m](const EntryView& e, const StateReader&) {
        return e.count == n || e.count == m
                   ? std::string()
                   : num(e.count) + " elements, expected " + num(n) + " or " + num(m);
    };
}

/// At most n elements.
Check count_at_most(std::size_t n) {
    return [n](const EntryView& e, const StateReader&) {
        return e.count <= n ? std::string()
                            : num(e.count) + " elements, more than the " + num(n) + " possible";
    };
}

/// As many elements as the entry `other`, read before, times k.
Check count_as(std::string other, std::size_t k = 1) {
    return [other = std::move(other), k](const EntryView& e, const StateReader& r) {
        const auto c = r.count_of(other);
        if (!c) return "no entry '" + other + "' before it";
        if (*c > std::numeric_limits<std::size_t>::max() / std::max<std::size_t>(k, 1) ||
            e.count != *c * k)
            return num(e.count) + " elements, expected " + (k == 1 ? "" : num(k) + " x ") + "the " +
                   num(*c) + " of '" + other + "'";
        return std::string();
    };
}

/// Every element a signed integer of e.size bytes (4 or 8) in [lo, hi].
Check values_in(std::int64_t lo, std::int64_t hi) {
    return [lo, hi](const EntryView& e, const StateReader&) {
        for (std::size_t k = 0; k < e.count; ++k) {
            std::int64_t v = 0;
            if (e.size == 4) {
                std::int32_t w;
                std::memcpy(&w, e.data + 4 * k, 4);
                v = w;
            } else if (e.size == 8) {
                std::memcpy(&v, e.data + 8 * k, 8);
            } else {
                return "element size " + num(e.size) + " is not that of an integer";
            }
            if (v < lo || v > hi)
                return "element " + num(k) + " is " + std::to_string(v) + ", outside [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]";
        }
        return std::string();
    };
}

/// Every 64-bit pair key (id_a << 32 | id_b) has both ids below n.
Check keys_below(std::size_t n) {
    return [n](const EntryView& e, const StateReader&) {
        for (std::size_t k = 0; k < e.count; ++k) {
            std::uint64_t v;
            std::memcpy(&v, e.data + 8 * k, 8);
            if ((v >> 32) >= n || (v & 0xffffffffu) >= n)
                return "key " + num(k) + " holds the ids " + num(v >> 32) + " and " +
                       num(v & 0xffffffffu) + ", not both below " + num(n);
        }
        return std::string();
    };
}

/// The byte at `offset` of every element (a bool) is 0 or 1.
Check flag_at(std::size_t offset) {
    return [offset](const EntryView& e, const StateReader&) {
        for (std::size_t k = 0; k < e.count; ++k)
            if (offset >= e.size || e.data[k * e.size + offset] > 1)
                return "element " + num(k) + " holds a flag that is neither 0 nor 1";
        return std::string();
    };
}

/// Every byte of the element equals that of `v` (a set-up constant).
template <class T>
Check equals(T v) {
    return [v](const EntryView& e, const StateReader&) {
        if (e.count == 1 && e.size == sizeof v && std::memcmp(e.data, &v, sizeof v) == 0)
            return std::string();
        return std::string("differs from this run's set-up (") +
               (std::is_floating_point_v<T> ? std::to_string(static_cast<double>(v))
                                            : std::to_string(static_cast<long long>(v))) +
               ")";
    };
}

} // namespace

CheckpointLimits run_checkpoint_limits(const RunCheckpointShape& sh) {
    CheckpointLimits L;
    const std::size_t n = sh.n, ng = sh.ng, nw = sh.n >= sh.ng ? sh.n - sh.ng : 0;
    const auto in = [](std::size_t hi) { return static_cast<std::int64_t>(hi) - 1; };
    const long cycles = std::max(0L, sh.cycles);
    // run_state's own members; cycles_done is checked against the header by the caller too.
    L.add("run.cycles_done", values_in(1, cycles - 1));
    L.add("run.s0", values_in(0, std::numeric_limits<std::int64_t>::max()));
    L.add("run.wall_before", count_is(1));
    L.add("run.start", count_at_most(64)); // a UTC time stamp
    L.add("run.settle", count_is(1));
    // Particles: every column of n, the wall offsets of n - ng, ids in [0, n).
    L.add("p.*", [n, nw](const EntryView& e, const StateReader& r) {
        return count_is(std::string_view(e.name) == "p.wall_x0" ? nw : n)(e, r);
    });
    L.add("p.id", values_in(0, in(n)));
    L.add("sys.drive", flag_at(24)); // Drive::on after three doubles
    L.add("sys.dt", count_is(1));
    L.add("sys.step", values_in(0, std::numeric_limits<std::int64_t>::max()));
    L.add("sys.t_offset", count_is(1));
    L.add("sys.rates", count_is(1));
    L.add("sys.ledger", count_is(1));
    L.add("sys.overlap_flag", flag_at(0));
    // Neighbour lists: build positions of every grain (none before the first build), the
    // overflow list of particles, pairs (grain, grain) and (grain, wall particle), plane lists of
    // grains, every column as long as its list's i.
    L.add("nl.x0", count_either(0, ng));
    L.add("nl.y0", count_as("nl.x0"));
    L.add("nl.over", count_at_most(n)); // grains and wall particles above the grid
    L.add("nl.over", values_in(0, in(n)));
    L.add("nl.gg.i", count_at_most(ng * (ng > 0 ? ng - 1 : 0) / 2));
    L.add("nl.gg.i", values_in(0, in(ng)));
    L.add("nl.gg.j", values_in(0, in(ng)));
    L.add("nl.gw.i", count_at_most(ng * nw));
    L.add("nl.gw.i", values_in(0, in(ng)));
    L.add("nl.gw.j", values_in(static_cast<std::int64_t>(ng), in(n)));
    for (const char* list : {"nl.gg", "nl.gw"})
        for (const char* col : {".j", ".rsum", ".c"})
            L.add(std::string(list) + col, count_as(std::string(list) + ".i"));
    for (const char* plane : {"nl.left", "nl.right", "nl.floor"}) {
        L.add(std::string(plane) + ".i", count_at_most(ng));
        L.add(std::string(plane) + ".i", values_in(0, in(ng)));
        L.add(std::string(plane) + ".c", count_as(std::string(plane) + ".i"));
    }
    // Contact history: on exactly if this run's law keeps one; then parallel to its list.
    L.add("nl.hist.enabled", equals(sh.history));
    L.add("nl.hist.stale_coeffs", flag_at(0));
    const std::pair<const char*, const char*> hist[] = {{"nl.hist.gg.", "nl.gg.i"},
                                                        {"nl.hist.gw.", "nl.gw.i"},
                                                        {"nl.hist.left.", "nl.left.i"},
                                                        {"nl.hist.right.", "nl.right.i"},
                                                        {"nl.hist.floor.", "nl.floor.i"}};
    for (const auto& [h, list] : hist) {
        for (const char* col : {"zeta", "c", "key"})
            L.add(std::string(h) + col, sh.history ? count_as(list) : count_is(0));
        L.add(std::string(h) + "key", keys_below(n));
    }
    L.add("nl.builds", values_in(0, std::numeric_limits<std::int64_t>::max()));
    L.add("nl.verdict", values_in(-1, 1));
    // Integrators: grain columns, the angular ones only with rotation.
    L.add("gear6.x*", count_is(ng));
    L.add("gear6.y*", count_is(ng));
    L.add("gear6.p*", count_is(sh.rotation ? ng : 0));
    L.add("verlet.ax", count_is(ng));
    L.add("verlet.ay", count_is(ng));
    L.add("verlet.al", count_is(sh.rotation ? ng : 0));
    L.add("engine.tripped", flag_at(0));
    // The displacement field: the grid as set up, arrays of its size, counters in range.
    const auto cells =
        static_cast<std::size_t>(std::max(0, sh.nx)) * static_cast<std::size_t>(std::max(0, sh.ny));
    const auto nfx = static_cast<std::size_t>(std::max(0, sh.nx + 1)) *
                     static_cast<std::size_t>(std::max(0, sh.ny));
    const auto nfy = static_cast<std::size_t>(std::max(0, sh.nx)) *
                     static_cast<std::size_t>(std::max(0, sh.ny + 1));
    const long max_iv = std::max(0L, sh.max_intervals);
    const int bi = std::max(1, sh.block_intervals);
    L.add("field.width", count_is(1));
    L.add("field.height", count_is(1));
    L.add("field.cell", count_is(1));
    L.add("field.nx", equals(static_cast<std::int32_t>(sh.nx)));
    L.add("field.ny", equals(static_cast<std::int32_t>(sh.ny)));
    L.add("field.block_intervals", equals(static_cast<std::int32_t>(bi)));
    L.add("field.intervals", values_in(0, max_iv));
    L.add("field.snapshots", values_in(0, max_iv + 1));
    L.add("field.outside", values_in(0, std::numeric_limits<std::int64_t>::max()));
    L.add("field.in_block", values_in(0, bi - 1));
    // The previous snapshot: every grain's, once there has been one.
    L.add("field.px", [ng](const EntryView& e, const StateReader& r) {
        const auto snaps = r.value_of<long>("field.snapshots");
        if (!snaps) return std::string("no entry 'field.snapshots' before it");
        return *snaps > 0 ? count_is(ng)(e, r) : count_either(0, ng)(e, r);
    });
    L.add("field.py", count_as("field.px"));
    for (const char* a : {"sx", "sy", "n", "mx", "my", "area", "bx", "by", "bn", "mbx", "mby",
                          "mbx2", "mby2", "nb", "mass_sum", "mass_start", "mass_now"})
        L.add(std::string("field.") + a, count_is(cells));
    for (const char* a : {"field.fx", "field.bfx"})
        L.add(a, count_is(nfx));
    for (const char* a : {"field.fy", "field.bfy"})
        L.add(a, count_is(nfy));
    // Block means: whole blocks, at most as many as the schedule has, blocks_done of them.
    const auto max_blocks = static_cast<std::size_t>(max_iv / bi);
    L.add("field.blk_fx", count_at_most(max_blocks * nfx));
    L.add("field.blk_fy", count_at_most(max_blocks * nfy));
    for (const char* a : {"field.blk_ux", "field.blk_uy", "field.blk_n"})
        L.add(a, count_at_most(max_blocks * cells));
    L.add("field.blocks_done", values_in(0, static_cast<std::int64_t>(max_blocks)));
    L.add("field.blocks_done", [nfx, nfy, cells](const EntryView& e, const StateReader& r) {
        std::int64_t b = 0;
        std::memcpy(&b, e.data, std::min<std::size_t>(e.size, sizeof b));
        const std::pair<const char*, std::size_t> per[] = {{"field.blk_fx", nfx},
                                                           {"field.blk_fy", nfy},
                                                           {"field.blk_ux", cells},
                                                           {"field.blk_uy", cells},
                                                           {"field.blk_n", cells}};
        for (const auto& [name, k] : per) {
            const auto c = r.count_of(name);
            if (!c || b < 0 || *c != static_cast<std::size_t>(b) * k)
                return std::to_string(b) + " blocks, but '" + name + "' holds " +
                       (c ? num(*c) : std::string("nothing")) + " values (" + num(k) +
                       " per block)";
        }
        return std::string();
    });
    // Ledger rows (one per cycle and the start) and particle frames (at most one per cycle).
    L.add("ledger.time", count_at_most(static_cast<std::size_t>(cycles) + 1));
    for (const char* a : {"ledger.kin_t", "ledger.kin_r", "ledger.pot", "ledger.el", "ledger.work",
                          "ledger.dn", "ledger.dt", "ledger.res"})
        L.add(a, count_as("ledger.time"));
    L.add("frames.xy", count_at_most(static_cast<std::size_t>(cycles) * ng * 2));
    L.add("frames.v", count_as("frames.xy"));
    L.add("frames.omega", count_at_most(static_cast<std::size_t>(cycles) * ng));
    L.add("frames.time", [ng](const EntryView& e, const StateReader& r) {
        const std::pair<const char*, std::size_t> per[] = {
            {"frames.xy", 2 * ng}, {"frames.v", 2 * ng}, {"frames.omega", ng}};
        for (const auto& [name, k] : per) {
            const auto c = r.count_of(name);
            if (!c || *c != e.count * k)
                return num(e.count) + " frames, but '" + name + "' holds " +
                       (c ? num(*c) : std::string("nothing")) + " values (" + num(k) +
                       " per frame)";
        }
        return std::string();
    });
    L.add("frames.step", count_as("frames.time"));
    return L;
}

} // namespace gs::engine::io
