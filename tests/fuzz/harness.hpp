// The fuzz harnesses (docs/validation.md#fuzzing): one function per reader, each taking the
// fuzzer's bytes and feeding them to the reader as a user's file would. A reader may accept the
// input or reject it with gs::InputError (the commands' exit status 2); any other exception, a
// crash, a hang or a sanitizer report is a finding. The libFuzzer targets (fuzz_*.cpp) call these
// functions; the unit test tests/unit/fuzz/test_fuzz_corpus.cpp runs every committed seed and
// regression input through them in the ordinary build.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/cli/options.hpp"
#include "analysis/fields/runs.hpp"
#include "analysis/gsa/tables.hpp"
#include "analysis/view/export.hpp"
#include "analysis/view/run_view.hpp"
#include "analysis/view/show.hpp"
#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/io/xdmf.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "study/sweep/sweep.hpp"

#ifndef GS_SOURCE_DIR
#error "GS_SOURCE_DIR must name the repository root"
#endif

namespace gs::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

/// A finding that is not a crash: the harness stops the process (libFuzzer records the input).
[[noreturn]] inline void finding(const std::string& what) {
    std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
    std::abort();
}

// --- scene parser -----------------------------------------------------------------------------

/// parse_scene; an accepted scene's canonical text must be a fixed point (parse -> text -> parse
/// -> text gives the same text: engine/scene/scene_yaml.hpp promises it, and run ids rely on it).
inline void scene_input(const std::uint8_t* data, std::size_t size) {
    engine::Scene s;
    try {
        s = engine::parse_scene(text_of(data, size), "fuzz.yaml");
    } catch (const InputError&) {
        return;
    }
    const std::string t1 = engine::to_canonical_yaml(s);
    engine::Scene s2;
    try {
        s2 = engine::parse_scene(t1, "canonical.yaml");
    } catch (const InputError& e) {
        finding(std::string("the canonical text of an accepted scene is rejected: ") + e.what() +
                "\n" + t1);
    }
    if (engine::to_canonical_yaml(s2) != t1)
        finding("the canonical text is not a fixed point:\n" + t1);
}

// --- sweep parser and design expansion ----------------------------------------------------------

/// Expansions larger than this are not run (a design of millions of runs is legal but slow to
/// expand, which the fuzzer would report as a hang); the reader is still exercised.
inline constexpr std::size_t kMaxFuzzPoints = 2000;

/// parse_sweep anchored in studies/sweeps/ (so "../scenes/small.yaml" resolves), then
/// expand_design when it is small.
inline void sweep_input(const std::uint8_t* data, std::size_t size) {
    const std::string path = std::string(GS_SOURCE_DIR) + "/studies/sweeps/fuzz.yaml";
    try {
        const study::Sweep sw = study::parse_sweep(text_of(data, size), path);
        if (sw.points() * static_cast<std::size_t>(std::max(1, sw.replicas)) <= kMaxFuzzPoints)
            (void)study::expand_design(sw);
    } catch (const InputError&) {
    }
}

// --- analysis options -------------------------------------------------------------------------

/// The `analysis:` block of a sweep file, then the scene-dependent defaults and range checks.
inline void options_input(const std::uint8_t* data, std::size_t size) {
    static const engine::Scene scene =
        engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    try {
        analysis::AnalysisOptions o;
        analysis::apply_analysis_block(o, text_of(data, size), "sweep.yaml");
        analysis::resolve_options(o, scene);
        (void)analysis::option_line(o);
    } catch (const InputError&) {
    }
}

// --- run-file reader --------------------------------------------------------------------------

/// Bytes -> a run file. Raw bytes would mostly exercise libhdf5's own format parser (Debian's
/// library, not this project's); instead the input describes a run file's content, which is
/// written with the project's writer and read back by every reader of run files. Layout:
/// byte 0: grains N = 1 + b % 6; byte 1: frames F = b % 4; byte 2: field nx = 1 + b % 4, ny = 1
/// + (b / 4) % 4; bytes 3-4: which parts of a consistent run file are written (bit per part);
/// then records of 3+ bytes replacing one dataset or attribute: (target, shape code, values...).
class RunFileBuilder {
  public:
    RunFileBuilder(const std::uint8_t* data, std::size_t size)
        : d_(data)
        , n_(size) {}

    void write(const std::string& path) {
        namespace L = engine::layout;
        const std::size_t ng = 1 + byte() % 6, nf = byte() % 4, fb = byte();
        const std::size_t nx = 1 + fb % 4, ny = 1 + (fb / 4) % 4;
        const unsigned parts = byte() | (static_cast<unsigned>(byte()) << 8);
        engine::io::RunFileWriter w(path);
        std::vector<std::string> done;
        // The overrides first (each path written once: the first record for it wins).
        while (pos_ + 3 <= n_) {
            const std::size_t t = byte() % targets().size();
            const Target& tg = targets()[t];
            const std::uint8_t shape = byte();
            if (tg.attr) {
                const std::string obj = tg.path;
                if (!w_has_group(w, obj, done)) {
                    w.create_group(obj);
                    done.push_back(obj);
                }
                done.push_back(obj + "@" + tg.name); // the consistent file's value is not set
                if (shape % 3 == 0)
                    w.attr(obj, tg.name, value());
                else if (shape % 3 == 1)
                    w.attr(obj, tg.name, static_cast<std::int64_t>(value_int()));
                else
                    w.attr(obj, tg.name, text(8));
                continue;
            }
            if (std::find(done.begin(), done.end(), tg.path) != done.end()) continue;
            const std::size_t rank = shape % 4;
            std::vector<std::size_t> dims;
            std::size_t count = 1;
            for (std::size_t k = 0; k < rank; ++k) {
                dims.push_back(byte() % 8);
                count *= dims.back();
            }
            if (rank == 0) dims = {1};
            if ((shape / 4) % 4 == 3) {
                w.write_string(tg.path, text(64));
            } else if ((shape / 4) % 4 == 2) {
                std::vector<std::int64_t> v(count);
                for (auto& x : v)
                    x = value_int();
                w.write(tg.path, v, dims);
            } else {
                std::vector<double> v(count);
                for (auto& x : v)
                    x = value();
                w.write(tg.path, v, dims);
            }
            done.push_back(tg.path);
        }
        auto put = [&](unsigned bit, const std::string& p, std::vector<std::size_t> dims,
                       double base) {
            if (!(parts & (1u << bit)) || std::find(done.begin(), done.end(), p) != done.end())
                return;
            std::size_t count = 1;
            for (const std::size_t x : dims)
                count *= x;
            std::vector<double> v(count);
            for (std::size_t i = 0; i < count; ++i)
                v[i] = base + 0.5 * static_cast<double>(i % 7);
            w.write(p, v, dims);
            done.push_back(p);
        };
        // The consistent file's attributes, unless a record set them.
        auto attr = [&](const std::string& obj, const std::string& name, auto v) {
            if (std::find(done.begin(), done.end(), obj + "@" + name) == done.end())
                w.attr(obj, name, v);
        };
        put(0, L::kGrainRadius, {ng}, 0.6);
        put(1, L::kGrainMass, {ng}, 1.0);
        if (nf > 0) {
            put(2, L::kFramePositions, {nf, ng, 2}, 2.0);
            put(2, L::kFrameTimes, {nf}, 0.1);
            put(3, L::kFrameVelocities, {nf, ng, 2}, -1.0);
            put(4, L::kFrameOmegas, {nf, ng}, -3.0);
            put(5, L::kFrameSteps, {nf}, 10.0);
        }
        put(6, L::kFinalPosition, {ng, 2}, 3.0);
        put(6, L::kFinalVelocity, {ng, 2}, 0.0);
        put(6, L::kFinalOmega, {ng}, 0.0);
        put(7, L::kWallX0, {3}, 0.0);
        put(7, L::kWallY, {3}, 0.0);
        put(7, L::kWallRadius, {3}, 1.0);
        for (const char* f :
             {L::kFieldUx, L::kFieldUy, L::kFieldUxSe, L::kFieldUySe, L::kFieldSamples,
              L::kFieldBlocks, L::kFieldAreaFraction, L::kFieldJx, L::kFieldJy})
            put(8, L::member(L::kDisplacement, f), {ny, nx}, 0.25);
        if (parts & (1u << 8)) {
            w.create_group(L::kDisplacement);
            attr(L::kDisplacement, L::kFieldCellSize, 2.0);
            attr(L::kDisplacement, L::kFieldIntervals, static_cast<std::int64_t>(4));
            attr(L::kDisplacement, L::kFieldNx, static_cast<std::int64_t>(nx));
            attr(L::kDisplacement, L::kFieldNy, static_cast<std::int64_t>(ny));
        }
        if ((parts & (1u << 9)) &&
            std::find(done.begin(), done.end(), L::kSceneDataset) == done.end())
            w.write_string(L::kSceneDataset, small_scene());
        if (parts & (1u << 10)) {
            w.create_group(L::kParameters);
            attr(L::kParameters, "width", 30.0);
            attr(L::kParameters, L::kGammaN, 1000.0);
            attr(L::kParameters, L::kSeed, static_cast<std::int64_t>(1));
        }
        if (parts & (1u << 11)) {
            w.create_group(L::kProvenance);
            attr(L::kProvenance, L::kComplete, static_cast<std::int64_t>(1));
            attr(L::kProvenance, L::kStatus, std::string("complete"));
        }
        w.commit();
    }

  private:
    struct Target {
        std::string path;
        bool attr = false;
        std::string name; // attribute name
    };
    static const std::vector<Target>& targets() {
        namespace L = engine::layout;
        static const std::vector<Target> t = [] {
            std::vector<Target> v;
            for (const char* p :
                 {L::kGrainRadius, L::kGrainMass, L::kFramePositions, L::kFrameTimes,
                  L::kFrameSteps, L::kFrameVelocities, L::kFrameOmegas, L::kFinalPosition,
                  L::kFinalVelocity, L::kFinalOmega, L::kWallX0, L::kWallY, L::kWallRadius,
                  L::kSceneDataset})
                v.push_back({p, false, ""});
            for (const char* f : {L::kFieldUx, L::kFieldUy, L::kFieldUxSe, L::kFieldUySe,
                                  L::kFieldSamples, L::kFieldAreaFraction, L::kFieldJx})
                v.push_back({L::member(L::kDisplacement, f), false, ""});
            v.push_back({L::kDisplacement, true, L::kFieldCellSize});
            v.push_back({L::kDisplacement, true, L::kFieldIntervals});
            v.push_back({L::kDisplacement, true, "x0"});
            v.push_back({L::kParameters, true, "width"});
            v.push_back({L::kParameters, true, L::kGammaN});
            v.push_back({L::kParameters, true, L::kSeed});
            v.push_back({L::kProvenance, true, L::kComplete});
            v.push_back({L::kProvenance, true, L::kStatus});
            v.push_back({L::kProvenance, true, L::kSteps});
            v.push_back({L::kGrainsFinal, true, "time"});
            v.push_back({L::kDisplacement, true, L::kFieldNx});
            v.push_back({L::kDisplacement, true, L::kFieldNy});
            return v;
        }();
        return t;
    }
    static bool w_has_group(engine::io::RunFileWriter&, const std::string& g,
                            const std::vector<std::string>& done) {
        return std::find(done.begin(), done.end(), g) != done.end();
    }
    static const std::string& small_scene() {
        static const std::string s = [] {
            std::ifstream in(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
            std::stringstream t;
            t << in.rdbuf();
            return t.str();
        }();
        return s;
    }
    std::uint8_t byte() { return pos_ < n_ ? d_[pos_++] : 0; }
    double value() {
        static const double table[16] = {0,      1,   -1, 0.5, 2,   10,   1e300, -1e300,
                                         1e-300, 3.5, -7, 100, 1e6, 0.25, 0,     0};
        const std::uint8_t b = byte();
        if (b == 0xfd) return std::numeric_limits<double>::quiet_NaN();
        if (b == 0xfe) return std::numeric_limits<double>::infinity();
        if (b == 0xff) return -std::numeric_limits<double>::infinity();
        return table[b % 16] + static_cast<double>(b / 16);
    }
    std::int64_t value_int() {
        const std::uint8_t b = byte();
        if (b == 0xff) return std::numeric_limits<std::int64_t>::max();
        if (b == 0xfe) return std::numeric_limits<std::int64_t>::min();
        return static_cast<std::int64_t>(b) - 16;
    }
    std::string text(std::size_t max) {
        std::string s;
        const std::size_t len = byte() % (max + 1);
        for (std::size_t i = 0; i < len && pos_ < n_; ++i) {
            const char c = static_cast<char>(byte());
            s += c == '\0' ? ' ' : c;
        }
        return s;
    }

    const std::uint8_t* d_;
    std::size_t n_;
    std::size_t pos_ = 0;
};

/// A scratch folder for one input (in /dev/shm when there is one: the fuzzer writes a file per
/// input).
class FuzzDir {
  public:
    FuzzDir() {
        std::error_code ec;
        const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                               ? std::filesystem::path("/dev/shm")
                                               : std::filesystem::temp_directory_path();
        std::string pattern = (base / "gs_fuzz_XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~FuzzDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    FuzzDir(const FuzzDir&) = delete;
    FuzzDir& operator=(const FuzzDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

/// Every reader of run files on the file the input describes: the XDMF sidecar (any
/// std::exception is allowed there: run_scene reports it without failing the run), and the
/// readers behind `study show`, `study export` and `study analyze` (InputError only).
inline void runfile_input(const std::uint8_t* data, std::size_t size) {
    FuzzDir dir;
    const std::filesystem::path folder = dir.path() / "runs" / "r";
    std::filesystem::create_directories(folder);
    const std::string file = (folder / "run.h5").string();
    try {
        RunFileBuilder(data, size).write(file);
    } catch (const std::exception&) {
        return; // the description is one the writer refuses: nothing to read
    }
    try {
        const engine::io::RunFileReader r(file);
        (void)engine::io::xdmf_text(r, "run.h5");
    } catch (const std::exception&) {
    }
    using K = analysis::FrameChoice::Kind;
    for (const analysis::FrameChoice c :
         {analysis::FrameChoice{K::all, -1}, analysis::FrameChoice{K::one, -1},
          analysis::FrameChoice{K::one, 1}, analysis::FrameChoice{K::final_state, -1}}) {
        for (const bool field : {false, true}) {
            try {
                const analysis::RunView v = analysis::load_run_view(file, c, field);
                std::ostringstream out;
                analysis::write_export(out, v, analysis::ExportFormat::lammps_dump);
                analysis::write_export(out, v, analysis::ExportFormat::xyz);
                // One colour per input (the first byte picks it): the script is the slow part.
                analysis::ShowOptions o;
                o.colour = static_cast<analysis::Colour>(size > 0 ? data[0] % 3 : 0);
                o.field = field;
                try {
                    (void)analysis::write_show_script({v}, {"t"}, o, dir.path().string(),
                                                      "out.png");
                } catch (const InputError&) {
                }
            } catch (const InputError&) {
            }
        }
    }
    try {
        const analysis::Discovery d = analysis::discover_runs(dir.path().string());
        for (const analysis::RunRecord& rec : d.used) {
            (void)analysis::load_binned_field(rec);
            (void)analysis::load_frames(rec);
            (void)analysis::load_particles(rec);
        }
    } catch (const InputError&) {
    }
}

// --- study gsa's CSV inputs -------------------------------------------------------------------

/// The two tables of `study gsa`: the bytes before the first NUL are the design CSV, the bytes
/// up to a second NUL the response CSV (without a NUL, the same text is both); the byte after a
/// second NUL picks the method (from the blocks, morris, saltelli, rank) and the intervals (5
/// bootstrap resamples, or none); without it, the method comes from the blocks with 5
/// resamples. gsa.csv and report.md are then written to strings. Tables are accepted or refused
/// with gs::InputError; any other exception (the estimators' std::invalid_argument among them)
/// is a finding, and so is a gsa.csv whose rows do not read back with the header's width.
inline void gsa_csv_input(const std::uint8_t* data, std::size_t size) {
    const std::string all = text_of(data, size);
    const std::size_t nul = all.find('\0');
    const std::string design = nul == std::string::npos ? all : all.substr(0, nul);
    std::string resp = nul == std::string::npos ? all : all.substr(nul + 1);
    const std::size_t nul2 = resp.find('\0');
    const std::uint8_t control = nul2 != std::string::npos && nul2 + 1 < resp.size()
                                     ? static_cast<std::uint8_t>(resp[nul2 + 1])
                                     : 0;
    if (nul2 != std::string::npos) resp.resize(nul2);
    analysis::gsa::TableOptions o;
    static const char* methods[4] = {"", "morris", "saltelli", "rank"};
    o.method = methods[control % 4];
    o.bootstrap = (control / 4) % 2 ? 0 : 5;
    try {
        const analysis::gsa::Table d = analysis::gsa::parse_table(design, "design.csv");
        const analysis::gsa::Table r = analysis::gsa::parse_table(resp, "responses.csv");
        const analysis::gsa::TableResult res = analysis::gsa::gsa_tables(d, r, o);
        const std::string csv = analysis::gsa::gsa_csv(res);
        (void)analysis::gsa::gsa_report(res, "fuzz");
        const analysis::gsa::Table back = analysis::gsa::parse_table(csv, "gsa.csv");
        for (const auto& row : back.rows)
            if (row.size() != back.header.size())
                finding("a gsa.csv row has " + std::to_string(row.size()) + " fields, the header " +
                        std::to_string(back.header.size()) + ":\n" + csv);
    } catch (const InputError&) {
    } catch (const std::exception& e) {
        finding(std::string("study gsa threw a non-input error: ") + e.what());
    }
}

} // namespace gs::fuzz
