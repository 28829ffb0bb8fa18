// Checkpoint files (see checkpoint.hpp).
#include "engine/io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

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
    return static_cast<std::size_t>(count);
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
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail("open");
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

std::optional<LoadedCheckpoint> read_checkpoint(const std::string& path,
                                                const CheckpointId& expected) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return std::nullopt;
    std::ifstream f(path, std::ios::binary);
    if (!f) throw CheckpointCorrupt("cannot open it");
    const std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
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
    c.payload.assign(all, kHeaderBytes, static_cast<std::size_t>(payload));
    return c;
}

} // namespace gs::engine::io
