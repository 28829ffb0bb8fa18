// The sweep reader's parts, one file per block of the sweep file (docs/studies.md, "Sweep
// file"): reader.cpp the top-level keys and the base scene, reader_axes.cpp `set`, `vary`, `zip`
// and `variants`, reader_sample.cpp `sample` and the factor distributions, reader_refine.cpp
// `refine`. Private to study/sweep; every message has the scene parser's form "<file>:<line>:
// key '<key>': expected ..., got ..." (text::SourceError).
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>

#include "study/sweep/sweep.hpp"

namespace YAML {
class Node;
}

namespace gs::study::reader {

/// Largest count of a linspace/logspace axis and of sample points, and largest `replicas`.
inline constexpr std::size_t kMaxCount = 1000000;

/// Most values of a `choice` distribution (each value is validated against the base scene).
inline constexpr std::size_t kMaxChoices = 1000;

/// Largest number of design rows of a sweep (variants x grid points x sample points x
/// replicas), and largest `refine.max_runs`: each row is a resolved scene held in memory, and
/// each run a simulation of minutes.
inline constexpr std::size_t kMaxRuns = 1000000;

/// The line of each dotted scene key that `set` or an axis gives (a key is given once).
using KeyLines = std::map<std::string, int>;

/// The sweep file being read: the name in every message, and the checks the blocks share.
class Source {
  public:
    explicit Source(std::string file)
        : file_(std::move(file)) {}

    const std::string& file() const { return file_; }

    /// Throws the SourceError "<file>:<line>: <what>"; `key`: the sweep key or the dotted scene
    /// key the error is about ("" for none).
    [[noreturn]] void fail(int line, const std::string& what, const std::string& key = "") const;

    /// Refuses a key that is not a scene key naming one value (`seed`, a map, a typo); `noun`
    /// says what gave it ("axis", "set", "sample factor", ...).
    void check_key(const std::string& key, int line, const std::string& noun = "axis") const;

    /// A plain scalar that is a number (text::parse_number); else "<what>: expected a number".
    double number(const YAML::Node& n, const std::string& key, const std::string& what,
                  int line) const;

  private:
    std::string file_;
};

/// A factor's distribution, the one entry of `spec` besides `set` where `coupled`: the `sample`
/// block's forms (uniform, loguniform, normal, integer, choice), shared with `calibrate`; `noun`
/// names the factor's kind in messages ("sample factor", "calibrate factor").
design::Distribution read_distribution(const Source& src, const std::string& key,
                                       const YAML::Node& spec, int line, bool coupled,
                                       const std::string& noun);

/// Claims a scene key a factor sets (refusing one given elsewhere): (key, line, what).
using ClaimKey = std::function<void(const std::string&, int, const std::string&)>;

/// A coupled factor (docs/studies.md, "Coupled factors"): a name that is not a scene key, a
/// numeric distribution and `set:` a map of scene keys to {times: c, power: p} (the key's value
/// c x^p); each set key is claimed; `seen` holds the names (and keys) given so far.
design::Factor read_coupled(const Source& src, const std::string& name, const YAML::Node& spec,
                            int line, std::map<std::string, int>& seen, const ClaimKey& claim,
                            const std::string& noun);

/// `set`: the fixed values, into sw.set (their keys into `given`).
void read_set(Sweep& sw, const Source& src, const YAML::Node& v, int key_line, KeyLines& given);
/// `vary`: one group per axis, appended to sw.groups.
void read_vary(Sweep& sw, const Source& src, const YAML::Node& v, int key_line, KeyLines& given);
/// `zip`: one group of equal-length axes per entry, appended to sw.groups.
void read_zip(Sweep& sw, const Source& src, const YAML::Node& z, int key_line, KeyLines& given);
/// `variants`: into sw.variants; a key an axis or `set` gives is refused.
void read_variants(Sweep& sw, const Source& src, const YAML::Node& v, int key_line,
                   const KeyLines& given);
/// `sample`: into sw.sample; a key an axis, `set` or a variant gives is refused.
void read_sample(Sweep& sw, const Source& src, const YAML::Node& v, int key_line,
                 const KeyLines& given);
/// `refine`: into sw.refine (after the axes, variants and sample, which it checks).
void read_refine(Sweep& sw, const Source& src, const YAML::Node& v, int key_line);
/// `calibrate`: into sw.calibrate (a sweep without vary, zip, variants, sample or refine).
void read_calibrate(Sweep& sw, const Source& src, const YAML::Node& v, int key_line,
                    const KeyLines& given);

} // namespace gs::study::reader
