// Stable hashes behind run seeds and run ids (docs/studies.md, "Seeds and run ids") and the
// designs' random draws: FNV-1a 64 over bytes, finished with the SplitMix64 mixer. They sit here,
// at the bottom of study/, because both study/design (the draws) and study/sweep (seeds, ids) use
// them. These are part of the results' identity: changing them changes every seed and id, so they
// are fixed forever.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gs::study {

/// FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
constexpr std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    return h;
}

/// SplitMix64's output function (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

/// splitmix64(fnv1a64(bytes)): the hash used for seeds and ids.
constexpr std::uint64_t stable_hash(std::string_view bytes) {
    return splitmix64(fnv1a64(bytes));
}

/// 16 lower-case hex digits.
inline std::string hex16(std::uint64_t v) {
    constexpr char digits[] = "0123456789abcdef";
    std::string out(16, '0');
    for (int i = 15; i >= 0; --i, v >>= 4)
        out[static_cast<std::size_t>(i)] = digits[v & 0xf];
    return out;
}

} // namespace gs::study
