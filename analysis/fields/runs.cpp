// Study-folder discovery and run-file loading (see runs.hpp).
#include "analysis/fields/runs.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>
#include <utility>

#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/csv.hpp"

namespace gs::analysis {

namespace layout = engine::layout;

namespace fs = std::filesystem;
using engine::io::RunFileReader;

namespace {

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string attr_or(const RunFileReader& r, const std::string& obj, const std::string& name,
                    const std::string& fallback = "") {
    if (!r.has_attr(obj, name)) return fallback;
    try {
        return r.attr_string(obj, name);
    } catch (const std::exception&) {
        return fallback;
    }
}

/// Canonical scene text without the study's free keys and the seed: runs of one study differ
/// only there.
std::string base_form(const engine::Scene& s, std::vector<std::string> free_keys) {
    free_keys.push_back("seed");
    return engine::canonical_yaml_without(s, free_keys);
}

std::string key_names(const std::vector<std::string>& keys) {
    std::string out;
    for (const std::string& k : keys)
        out += (out.empty() ? "" : ", ") + k;
    return out;
}

/// Lines of a that differ from b (canonical forms have the same key order), trimmed.
std::string differing_keys(const std::string& a, const std::string& b) {
    std::istringstream sa(a), sb(b);
    std::string la, lb, out;
    int shown = 0;
    while (std::getline(sa, la)) {
        if (!std::getline(sb, lb)) lb.clear();
        if (la == lb) continue;
        const auto t = la.find_first_not_of(' ');
        if (shown++ < 4)
            out += (out.empty() ? "" : "; ") + la.substr(t == std::string::npos ? 0 : t);
    }
    if (shown > 4) out += "; ...";
    return out.empty() ? "layout" : out;
}

template <class T>
T most_common(const std::vector<T>& v) {
    std::map<T, int> count;
    for (const T& x : v)
        ++count[x];
    T best{};
    int n = -1;
    for (const auto& [k, c] : count)
        if (c > n) {
            best = k;
            n = c;
        }
    return best;
}

struct Candidate {
    RunRecord rec;
    std::string base;
};

} // namespace

Discovery discover_runs(const std::string& dir, const std::string& expected_sweep,
                        const std::vector<std::string>& free_keys) {
    if (!fs::is_directory(dir)) throw InputError(dir + ": no such study folder");
    const fs::path runs = fs::path(dir) / layout::kRunsDir;
    // A sweep's folder (DIR/runs/*/run.h5), one run's folder (DIR/run.h5, as `study run --out DIR`
    // writes it) or a folder of such run folders (DIR/*/run.h5, e.g. several `study run --set`).
    auto is_run_folder = [](const fs::path& f) {
        return fs::exists(f / layout::kRunFile) || fs::exists(f / layout::kFailedRunFile);
    };
    std::vector<fs::path> folders;
    if (fs::is_directory(runs)) {
        for (const auto& e : fs::directory_iterator(runs))
            folders.push_back(e.path());
    } else if (is_run_folder(dir)) {
        folders.push_back(fs::path(dir));
    } else {
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_directory() && is_run_folder(e.path())) folders.push_back(e.path());
        if (folders.empty())
            throw InputError(dir + ": no runs/ folder and no run folder (expected a sweep's " +
                             runs.string() + "/*/run.h5, a run folder " +
                             (fs::path(dir) / "run.h5").string() + " or run folders " +
                             (fs::path(dir) / "*" / "run.h5").string() + ")");
    }
    Discovery d;
    const fs::path sweep_file = fs::path(dir) / layout::kSweepCopy;
    std::string sweep_name = expected_sweep;
    if (fs::exists(sweep_file)) {
        d.sweep_text = read_text(sweep_file);
        if (sweep_name.empty()) {
            try {
                const YAML::Node n = YAML::Load(d.sweep_text);
                if (n.IsMap() && n["name"] && n["name"].IsScalar())
                    sweep_name = n["name"].as<std::string>();
            } catch (const YAML::Exception&) {
                // analysis options are parsed (and reported) separately; no name here
            }
        }
    }

    std::sort(folders.begin(), folders.end());

    std::vector<Candidate> cands;
    for (const fs::path& f : folders) {
        if (!fs::is_directory(f)) {
            d.left_out.push_back({f.string(), "not a run folder"});
            continue;
        }
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(f))
            files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& p : files) {
            const std::string name = p.filename().string();
            if (name.ends_with(layout::kTmpSuffix))
                d.left_out.push_back({p.string(), "partial: temporary file (run incomplete or "
                                                  "still being written)"});
            else if (name == layout::kFailedRunFile) {
                std::string why = "failed run";
                try {
                    RunFileReader r(p.string());
                    const std::string err = attr_or(r, layout::kProvenance, layout::kError);
                    if (!err.empty()) why += ": " + err;
                } catch (const std::exception&) {
                }
                d.left_out.push_back({p.string(), why});
            }
        }
        const fs::path rp = f / layout::kRunFile;
        if (!fs::exists(rp)) {
            const bool other = std::any_of(files.begin(), files.end(), [](const fs::path& p) {
                const std::string n = p.filename().string();
                return n.ends_with(layout::kTmpSuffix) || n == layout::kFailedRunFile;
            });
            if (!other) d.left_out.push_back({f.string(), "no run.h5 in the run folder"});
            continue;
        }
        Candidate c;
        RunRecord& rec = c.rec;
        rec.path = rp.string();
        try {
            RunFileReader r(rec.path);
            const std::string status = attr_or(r, layout::kProvenance, layout::kStatus, "(none)");
            const bool complete = r.has_attr(layout::kProvenance, layout::kComplete) &&
                                  r.attr_int(layout::kProvenance, layout::kComplete) == 1;
            if (!complete || status != "complete") {
                d.left_out.push_back(
                    {rec.path,
                     "not a result: /provenance complete != 1 (status '" + status + "')"});
                continue;
            }
            if (!r.has(layout::member(layout::kDisplacement, layout::kFieldUx))) {
                d.left_out.push_back({rec.path, "no /fields/displacement"});
                continue;
            }
            rec.scene = engine::parse_scene(r.read_string(layout::kSceneDataset), rec.path);
            rec.gamma_n = r.attr_double(layout::kParameters, layout::kGammaN);
            rec.seed = static_cast<std::uint64_t>(r.attr_int(layout::kParameters, layout::kSeed));
            for (const char* k : {"sweep", "run_id", "replica", "git_revision", "engine_version",
                                  "start_time", "end_time", "host", "scene_file"})
                if (r.has_attr(layout::kProvenance, k))
                    rec.provenance[k] = attr_or(r, layout::kProvenance, k);
            rec.sweep = rec.provenance.count("sweep") ? rec.provenance["sweep"] : "";
            rec.replica = rec.provenance.count("replica") ? rec.provenance["replica"] : "";
            rec.id = rec.provenance.count("run_id") && !rec.provenance["run_id"].empty()
                         ? rec.provenance["run_id"]
                         : f.filename().string();
            const std::vector<double> m = r.read_doubles(layout::kGrainMass);
            rec.mean_grain_mass =
                m.empty() ? 0.0 : std::accumulate(m.begin(), m.end(), 0.0) / m.size();
            rec.has_frames = r.has(layout::kFramePositions);
        } catch (const std::exception& e) {
            d.left_out.push_back({rec.path, std::string("unreadable: ") + e.what()});
            continue;
        }
        c.base = base_form(rec.scene, free_keys);
        cands.push_back(std::move(c));
    }

    if (!cands.empty()) {
        // A name from sweep.yaml that no run records (e.g. a renamed sweep) is not trusted over
        // the runs themselves; an explicit expected_sweep is.
        const bool from_file = expected_sweep.empty() && !sweep_name.empty();
        if (from_file && std::none_of(cands.begin(), cands.end(), [&](const Candidate& c) {
                return c.rec.sweep == sweep_name;
            })) {
            d.note = "sweep.yaml names the sweep '" + sweep_name +
                     "', but no run records it; the most common sweep of the runs is used";
            sweep_name.clear();
        }
        if (sweep_name.empty()) {
            std::vector<std::string> sw;
            for (const Candidate& c : cands)
                sw.push_back(c.rec.sweep);
            sweep_name = most_common(sw);
        }
        // A run another sweep computed is this study's when the study's index.csv lists its id:
        // runs are content-addressed, so `study run` takes a run of the same scene and seed
        // found in the folder (copied from another study, or shared by two sweeps) as its own.
        std::set<std::string> members;
        const fs::path index = fs::path(dir) / layout::kIndexCsv;
        if (fs::exists(index)) {
            try { // RFC 4180 rows (an error field may hold commas or line breaks); id first
                const auto rows = text::parse_csv(read_text(index));
                for (std::size_t k = 1; k < rows.size(); ++k)
                    if (!rows[k].empty()) members.insert(rows[k][0]);
            } catch (const std::runtime_error&) {
                members.clear(); // a damaged index: only the study's own runs are used
            }
        }
        std::vector<Candidate> kept;
        for (Candidate& c : cands) {
            if (c.rec.sweep != sweep_name && !members.count(c.rec.id))
                d.left_out.push_back({c.rec.path, "foreign: sweep '" + c.rec.sweep + "' (study: '" +
                                                      sweep_name + "')"});
            else
                kept.push_back(std::move(c));
        }
        cands.swap(kept);
    }
    d.sweep = sweep_name;
    if (!cands.empty()) {
        std::vector<std::string> names;
        for (const Candidate& c : cands)
            names.push_back(c.rec.scene.name);
        d.scene_name = most_common(names);
        std::vector<std::string> bases;
        for (const Candidate& c : cands)
            if (c.rec.scene.name == d.scene_name) bases.push_back(c.base);
        const std::string base = most_common(bases);
        // Duplicates: the same resolved scene, seed included (the same run computed twice).
        std::set<std::string> seen;
        std::map<std::string, std::string> first;
        for (Candidate& c : cands) {
            if (c.rec.scene.name != d.scene_name) {
                d.left_out.push_back({c.rec.path, "foreign: scene '" + c.rec.scene.name +
                                                      "' (study: '" + d.scene_name + "')"});
                continue;
            }
            if (c.base != base) {
                d.left_out.push_back({c.rec.path, "foreign: scene differs from the study's "
                                                  "beyond " +
                                                      key_names(free_keys) + " and seed (" +
                                                      differing_keys(c.base, base) + ")"});
                continue;
            }
            const std::string key = engine::to_canonical_yaml(c.rec.scene);
            if (!seen.insert(key).second) {
                d.left_out.push_back(
                    {c.rec.path, "duplicate of " + first[key] + " (the same scene and seed)"});
                continue;
            }
            first[key] = c.rec.id;
            d.used.push_back(std::move(c.rec));
        }
    }
    std::sort(d.used.begin(), d.used.end(), [](const RunRecord& a, const RunRecord& b) {
        if (a.gamma_n != b.gamma_n) return a.gamma_n > b.gamma_n;
        return a.seed < b.seed;
    });
    return d;
}

namespace {

/// Runs a loader, turning the reader's own failures (a dataset of another type, an unreadable
/// object: the file's fault) into the InputError every other bad input gives.
std::string format_count(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
}

template <class F>
auto as_input_error(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
}

/// A stored field the analysis can use: sample and block counts finite in every cell; means,
/// solid fraction and mass fluxes finite wherever a cell has samples (the engine writes NaN for
/// the means of a cell without any; a standard error may be NaN with fewer than two blocks).
/// A non-finite value there means the run went wrong (NaN or infinite positions): refused,
/// naming the file, the dataset and the first such cell, rather than analysed into indicators
/// that are silently NaN.
void check_finite(const RunRecord& run, const Field& f) {
    const Grid& g = f.grid;
    auto refuse = [&](const char* name, std::size_t c, double v, const std::string& why) {
        const std::size_t ix = c % static_cast<std::size_t>(g.nx);
        const std::size_t iy = c / static_cast<std::size_t>(g.nx);
        throw InputError(run.path + ": " + layout::kDisplacement + "/" + name + " is " +
                         std::to_string(v) + " at cell (ix " + std::to_string(ix) + ", iy " +
                         std::to_string(iy) + ")" + why +
                         ": expected a finite value (a run whose grains left the numbers?); the "
                         "run cannot be analysed");
    };
    for (std::size_t c = 0; c < g.size(); ++c) {
        if (!std::isfinite(f.samples[c])) refuse(layout::kFieldSamples, c, f.samples[c], "");
        if (!std::isfinite(f.blocks[c])) refuse(layout::kFieldBlocks, c, f.blocks[c], "");
        if (!(f.samples[c] > 0)) continue;
        const std::string held = ", which holds " + format_count(f.samples[c]) + " samples";
        for (const auto& [name, v] :
             {std::pair{layout::kFieldUx, &f.ux}, std::pair{layout::kFieldUy, &f.uy},
              std::pair{layout::kFieldAreaFraction, &f.phi}, std::pair{layout::kFieldJx, &f.jx},
              std::pair{layout::kFieldJy, &f.jy}})
            if (!std::isfinite((*v)[c])) refuse(name, c, (*v)[c], held);
    }
}

Field binned_field(const RunRecord& run) {
    RunFileReader r(run.path);
    const std::string g = layout::kDisplacement;
    Grid grid;
    const std::int64_t nx = r.attr_int(g, layout::kFieldNx), ny = r.attr_int(g, layout::kFieldNy);
    // A grid of more than 1e8 cells is no field of a run (the paper's has 50 x 60).
    if (nx < 1 || ny < 1 || nx > 100000 || ny > 100000 || nx * ny > 100000000)
        throw InputError(run.path + ": " + g + "@nx, ny = " + std::to_string(nx) + ", " +
                         std::to_string(ny) + ": expected a grid of 1 to 1e8 cells");
    grid.nx = static_cast<int>(nx);
    grid.ny = static_cast<int>(ny);
    grid.cell = r.attr_double(g, layout::kFieldCellSize);
    if (!(grid.cell > 0) || !std::isfinite(grid.cell))
        throw InputError(run.path + ": " + g + "@cell_size: expected a positive number");
    Field f;
    f.allocate(grid);
    auto get = [&](const char* name, std::vector<double>& v) {
        std::vector<std::size_t> dims;
        v = r.read_doubles(g + "/" + name, &dims);
        if (v.size() != grid.size())
            throw InputError(run.path + ": " + g + "/" + name + " has " + std::to_string(v.size()) +
                             " values, expected ny x nx = " + std::to_string(grid.size()));
    };
    get(layout::kFieldUx, f.ux);
    get(layout::kFieldUy, f.uy);
    get(layout::kFieldUxSe, f.ux_se);
    get(layout::kFieldUySe, f.uy_se);
    get(layout::kFieldSamples, f.samples);
    get(layout::kFieldBlocks, f.blocks);
    get(layout::kFieldAreaFraction, f.phi);
    get(layout::kFieldJx, f.jx);
    get(layout::kFieldJy, f.jy);
    check_finite(run, f);
    const double intervals = static_cast<double>(r.attr_int(g, layout::kFieldIntervals));
    const double area = grid.cell * grid.cell;
    for (std::size_t c = 0; c < grid.size(); ++c)
        f.jx_se[c] = intervals > 0 && std::isfinite(f.ux_se[c])
                         ? run.mean_grain_mass * f.samples[c] * f.ux_se[c] / (area * intervals)
                         : (f.samples[c] > 0 ? std::numeric_limits<double>::quiet_NaN() : 0.0);
    f.method = "binning";
    const std::string ffx = g + "/" + layout::kFieldFluxX;
    if (r.has(ffx)) {
        auto ff = std::make_shared<FaceFluxes>();
        ff->grid = grid;
        ff->intervals = intervals;
        auto get_n = [&](const std::string& path, std::vector<double>& v, std::size_t n) {
            v = r.read_doubles(path);
            if (v.size() != n)
                throw InputError(run.path + ": " + path + " has " + std::to_string(v.size()) +
                                 " values, expected " + std::to_string(n));
        };
        get_n(ffx, ff->fx, ff->nfx());
        get_n(g + "/" + layout::kFieldFluxY, ff->fy, ff->nfy());
        get_n(g + "/" + layout::kFieldMassStart, ff->mass_start, grid.size());
        get_n(g + "/" + layout::kFieldMassEnd, ff->mass_end, grid.size());
        get_n(g + "/" + layout::kFieldMassMean, ff->mass_mean, grid.size());
        const std::string b = layout::kBlockMeans;
        if (r.has(b + "/" + layout::kBlockFluxX)) {
            const std::int64_t nb = r.attr_int(b, layout::kBlockCount);
            if (nb < 0 || nb > 10000000)
                throw InputError(run.path + ": " + b + "@" + layout::kBlockCount + " = " +
                                 std::to_string(nb) + ": expected 0 to 1e7 blocks");
            ff->blocks = static_cast<std::size_t>(nb);
            ff->block_intervals = static_cast<double>(r.attr_int(b, layout::kBlockIntervals));
            get_n(b + "/" + layout::kBlockFluxX, ff->block_fx, ff->blocks * ff->nfx());
            get_n(b + "/" + layout::kBlockFluxY, ff->block_fy, ff->blocks * ff->nfy());
            get_n(b + "/" + layout::kBlockUx, ff->block_ux, ff->blocks * grid.size());
            get_n(b + "/" + layout::kBlockUy, ff->block_uy, ff->blocks * grid.size());
            get_n(b + "/" + layout::kBlockSamples, ff->block_samples, ff->blocks * grid.size());
        }
        f.faces = std::move(ff);
    }
    return f;
}

std::optional<Frames> frames_of(const RunRecord& run) {
    if (!run.has_frames) return std::nullopt;
    RunFileReader r(run.path);
    std::vector<std::size_t> dims;
    const std::vector<double> xy = r.read_doubles(layout::kFramePositions, &dims);
    const std::vector<double> t = r.read_doubles(layout::kFrameTimes);
    if (dims.size() != 3 || dims[2] != 2 || dims[0] != t.size()) return std::nullopt;
    Frames f;
    f.grains = dims[1];
    f.mass = r.read_doubles(layout::kGrainMass);
    f.radius = r.read_doubles(layout::kGrainRadius);
    if (f.mass.size() != f.grains || f.radius.size() != f.grains)
        throw InputError(run.path + ": " + layout::kFramePositions + " has " +
                         std::to_string(f.grains) + " grains, but " + layout::kGrainMass + " and " +
                         layout::kGrainRadius + " have " + std::to_string(f.mass.size()) + " and " +
                         std::to_string(f.radius.size()));
    const engine::Scene& s = run.scene;
    const double period = 1.0 / s.drive.frequency;
    f.interval = period / s.schedule.snapshots_per_cycle;
    const double t0 = s.schedule.transient_cycles * period - 1e-6 * period;
    const std::size_t per = f.grains * 2;
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] < t0) continue;
        f.time.push_back(t[k]);
        f.xy.insert(f.xy.end(), xy.begin() + static_cast<std::ptrdiff_t>(k * per),
                    xy.begin() + static_cast<std::ptrdiff_t>((k + 1) * per));
    }
    if (f.count() < 2) return std::nullopt;
    const long every = std::max(1, s.output.snapshot_every);
    f.block_pairs = std::max(1L, static_cast<long>(s.output.block_cycles) / every);
    return f;
}

ParticlePicture particles(const RunRecord& run) {
    RunFileReader r(run.path);
    ParticlePicture p;
    const std::vector<double> pos = r.read_doubles(layout::kFinalPosition);
    const std::vector<double> vel = r.read_doubles(layout::kFinalVelocity);
    p.r = r.read_doubles(layout::kGrainRadius);
    if (pos.size() != 2 * p.r.size() || vel.size() != 2 * p.r.size())
        throw InputError(run.path + ": " + layout::kFinalPosition + " and " +
                         layout::kFinalVelocity + " hold " + std::to_string(pos.size()) + " and " +
                         std::to_string(vel.size()) + " values, expected 2 x " +
                         std::to_string(p.r.size()) + " grains");
    for (std::size_t i = 0; i < p.r.size(); ++i) {
        p.x.push_back(pos[2 * i]);
        p.y.push_back(pos[2 * i + 1]);
        p.speed.push_back(std::hypot(vel[2 * i], vel[2 * i + 1]));
    }
    if (r.has(layout::kWallX0)) {
        p.wx = r.read_doubles(layout::kWallX0);
        p.wy = r.read_doubles(layout::kWallY);
        p.wr = r.read_doubles(layout::kWallRadius);
        if (p.wy.size() != p.wx.size() || p.wr.size() != p.wx.size())
            throw InputError(run.path + ": the wall datasets under " + layout::kWalls +
                             " differ in length");
    }
    return p;
}

} // namespace

Field load_binned_field(const RunRecord& run) {
    return as_input_error([&] { return binned_field(run); });
}

std::optional<Frames> load_frames(const RunRecord& run) {
    return as_input_error([&] { return frames_of(run); });
}

ParticlePicture load_particles(const RunRecord& run) {
    return as_input_error([&] { return particles(run); });
}

} // namespace gs::analysis
