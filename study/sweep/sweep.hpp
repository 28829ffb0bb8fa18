// Sweep files (docs/studies.md, "Sweep file"): a base scene, fixed values and axes over
// dotted scene keys (values, linspace, logspace; a product, with zipped groups), replicas and a
// master seed. expand() turns a sweep into its runs in a fixed order, each with a derived seed and
// a content-addressed id.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene/scene.hpp"
#include "study/design/design.hpp"

namespace gs::study {

/// One value of an axis, as YAML scalar text (numbers of linspace/logspace are formatted here).
struct AxisValue {
    std::string text;
    bool quoted = false; // a quoted scalar stays a string for the scene parser
};

/// How an axis's values were given: a list, or evenly spaced (linspace, logspace) from `first`
/// to `last` in `count` points.
enum class AxisForm { values, linspace, logspace };

/// The values of one dotted scene key.
struct Axis {
    std::string key; // e.g. "material.gamma_n"
    std::vector<AxisValue> values;
    int line = 0; // line of the key in the sweep file
    AxisForm form = AxisForm::values;
    double first = 0, last = 0; // linspace, logspace: the endpoints as written
};

/// Value i of linspace/logspace [first, last, count] as a number (the endpoints exactly as
/// written, inner points rounded to 12 significant digits); the axis's values are its
/// format_display texts. Used by the reader and by refinement, so a refined point has the value,
/// hence the scene, seed and id, it has in the finer grid it belongs to.
double grid_value(AxisForm form, double first, double last, std::size_t count, std::size_t i);

/// `refine:` (docs/studies.md, "Refining a boundary"): bisect the brackets of one
/// linspace/logspace axis where a named response differs between neighbouring points, round
/// after round, until every such bracket is at most `width` wide (in ln of the value for a
/// logspace axis) or the next round would exceed `max_runs` runs in all. With `replicas` (more
/// than the sweep's), the ends of the brackets left whose class seed noise may have decided are
/// then topped up to that many replicas (docs/studies.md, "Topping up the bracket ends").
struct Refine {
    std::string axis;     // a `vary` axis (linspace or logspace)
    std::string response; // a registered response (study/sweep/refine.hpp)
    double width = 0;     // > 0: in the axis's units, ln units for logspace
    std::size_t max_runs = 0;
    int replicas = 0; // 0: no top-up; else > the sweep's replicas
    int line = 0;     // line of `refine`
    int axis_line = 0, response_line = 0, width_line = 0, max_runs_line = 0, replicas_line = 0;
};

/// One factor of the product: a single axis, or a zipped group of axes of equal length whose i-th
/// values go together.
struct AxisGroup {
    std::vector<Axis> axes;
    bool zipped = false;
    int line = 0;
    std::size_t size() const { return axes.empty() ? 0 : axes.front().values.size(); }
};

/// A named set of scene overrides (`variants:`), expanded as one more axis (the outermost).
struct Variant {
    std::string name;
    std::vector<Axis> set; // one value each
    int line = 0;
};

/// A sampled design (`sample:`) over scene keys, crossed with the grid axes; its master seed is
/// the sweep's.
struct Sample {
    design::Design design;
    std::vector<int> factor_lines; // line of each factor's key
    int line = 0;
};

/// `calibrate:` (docs/calibration.md, "The calibrate study kind"): history matching in waves over
/// continuous factors (uniform or loguniform ranges; a loguniform factor is emulated in ln),
/// integer ones (emulated as continuous, designed and run rounded), coupled ones (a named
/// numeric factor setting scene keys times x^power, as the sample block's) and categorical ones
/// (choice: one emulator per combination of levels), against targets that are a response of the
/// per-run analysis at one gamma_n (set as material.gamma_n) or a transition: the gamma_n where
/// a response crosses a level, emulated over (factors, ln gamma_n) on the block's gamma_n grid.
/// Each point runs at every point target's gamma_n and every grid gamma_n with `replicas` seeds.
struct CalibrateFactor {
    std::string key; // dotted scene key; a coupled factor: its name
    enum Kind { uniform, loguniform, integer, choice } kind = uniform;
    double lo = 0, hi = 1;             // uniform, loguniform, integer: the range as written
    std::vector<AxisValue> choices;    // choice: its values
    std::vector<design::Coupling> set; // coupled: the scene keys it sets (empty: key itself)
    int line = 0;
};

struct CalibrateTarget {
    std::string response; // a per-run numeric response (the binary's registry)
    /// A transition target (`crosses`): the response crosses `value` at gamma_n, read with an
    /// error of ln_sd in ln gamma_n; else the response's value at gamma_n with error sd.
    bool crossing = false;
    double gamma_n = 0;
    std::string gamma_text; // material.gamma_n as the runs' scenes have it (point targets)
    double value = 0, sd = 0, discrepancy_sd = 0;
    double ln_sd = 0; // crossing: the observation error of ln gamma_n
    int line = 0;
};

struct Calibrate {
    std::vector<CalibrateFactor> factors; // in file order
    std::vector<CalibrateTarget> targets;
    /// `gamma_n:` the grid the transition targets are emulated on (ascending; empty without
    /// transition targets), and its texts as the runs' scenes have them.
    std::vector<double> gamma_grid;
    std::vector<std::string> gamma_grid_text;
    int gamma_line = 0;
    int replicas = 2; // seeds per (point, gamma_n), >= 2
    int first = 20, per_wave = 10, candidates = 5000, max_waves = 4;
    double cut = 3;
    int line = 0;
};

struct Sweep {
    std::string file;       // the sweep file, as read
    std::string text;       // its text (copied to <output>/sweep.yaml)
    std::string name;       // [A-Za-z0-9._-]+
    std::string scene_file; // base scene: the sweep file's folder / `scene`
    std::string scene_text;
    int scene_line = 0;
    std::uint64_t seed = 0; // master seed
    int replicas = 1;
    std::string output;            // results folder, relative to the working directory
    int output_line = 0;           // line of `output` in the sweep file; 0 for the default
    std::vector<Axis> set;         // `set`: fixed values (one each) applied to every run
    std::vector<AxisGroup> groups; // `vary` axes in file order, then `zip` groups in file order
    std::vector<Variant> variants; // `variants`, in file order (empty: none)
    int variants_line = 0;
    std::optional<Sample> sample;       // `sample`
    std::optional<Refine> refine;       // `refine`
    std::optional<Calibrate> calibrate; // `calibrate`

    /// Varied keys in column order: "variant" (with variants), the grid axes (the order of
    /// groups and of axes within them), then the sampled factors.
    std::vector<std::string> keys() const;
    /// Number of parameter points: variants x grid points x sample points (1 without any).
    std::size_t points() const;
    /// Sample points per grid point and variant (1 without a sample block).
    std::size_t sample_points() const;
};

/// One run of a sweep.
struct RunSpec {
    std::size_t index = 0; // position in the expansion (display, --shard); not part of identity
    std::string id;        // 16 hex digits: hash of the canonical scene and model version
    std::uint64_t seed = 0;
    int replica = 0;
    /// Varied key and its value in canonical text ("%.17g" for numbers), in Sweep::keys() order
    /// (a coupled factor: its own sampled value, under its name).
    std::vector<std::pair<std::string, std::string>> params;
    engine::Scene scene;   // fully resolved, seed set
    std::string canonical; // engine::to_canonical_yaml(scene)

    /// Value for display and index.csv: numbers in their shortest round-trip form.
    static std::string display(const std::string& canonical_value);
    /// "material.gamma_n=50 replica=0".
    std::string label() const;
};

/// True if the file parses as a YAML map with a top-level `scene` key (a scene has none). Missing
/// or unparsable files count as scenes, so the scene loader reports them in its own words.
bool is_sweep_file(const std::string& path);

/// Parse a sweep from text; `path` names it in messages and anchors the relative `scene` path.
/// Reads the base scene file. Throws gs::InputError "<file>:<line>: ..." on any bad input.
Sweep parse_sweep(const std::string& text, const std::string& path);

/// Read and parse a sweep file.
Sweep load_sweep(const std::string& path);

/// One row of a sweep's design: a run (index into Expansion::runs) at a parameter point, with
/// its sample block label ("A", "AB2", "T3S1", ...; "" for grids and plain samples).
struct DesignRow {
    std::size_t run = 0;
    std::string block;
    std::size_t point = 0; // parameter point (variant, grid point, sample point)
};

/// A sweep's runs and its design rows. Sampled designs may visit one scene at several points
/// (a Morris grid point two trajectories share, an AB_i row equal to A for a categorical
/// factor): such a scene is one run, which several design rows name.
struct Expansion {
    std::vector<RunSpec> runs;
    std::vector<DesignRow> rows; // points x replicas, in order
};

/// All runs in order: variants (slowest), then the product over groups (first group slowest,
/// last fastest), then the sample points, replicas innermost. Builds and validates each run's
/// scene; an invalid value is an InputError naming the sweep file, the line of the axis,
/// variant or factor and the scene's message; two grid points or variants with the same id are
/// an error, while a scene that sample points share is one run.
Expansion expand_design(const Sweep& sweep);
/// expand_design(sweep).runs.
std::vector<RunSpec> expand(const Sweep& sweep);

/// A calibration's waves replayed from its results folder (the binary registers the replayer: it
/// needs the analysis, which the study library does not link; study/cli/calibrate.hpp).
struct CalibrationReplay {
    Expansion expansion; // the runs of every wave so far, wave after wave
    int waves = 0;       // waves planned so far (the last one possibly still running)
    bool finished = false;
    std::string state; // one line: "running: ...", or why the waves stopped
    /// Files to write under the results folder (relative path -> text): waves/wave_K.csv,
    /// waves/summary.csv.
    std::vector<std::pair<std::string, std::string>> files;
};
/// root: the results folder ("": none, every run pending: what wave 1 runs).
using CalibrationReplayer =
    std::function<CalibrationReplay(const Sweep& sweep, const std::string& root)>;
/// check(name): "" if `name` is a response a target may use, else why not (with the names).
using CalibrationResponseCheck = std::function<std::string(const std::string& name)>;
void register_calibration(CalibrationReplayer replay, CalibrationResponseCheck check);
/// The registered replayer; throws InputError naming the sweep if none is (a program without
/// the analysis).
CalibrationReplay replay_calibration(const Sweep& sweep, const std::string& root);

/// Seed of a run: stable_hash("grainshake seed v1\nmaster: <m>\nreplica: <r>\n" + the canonical
/// text of its resolved scene with seed 0) shifted right by one (63 bits). It depends on the run's
/// own parameters only, so adding points, axes at the scene's value or replicas never changes it.
std::uint64_t derive_seed(std::uint64_t master, int replica, const std::string& canonical_seed0);

/// Id of a run: hex16(stable_hash("grainshake run v1\nmodel_version: <v>\n" + canonical)).
std::string run_id(const std::string& canonical_scene, int model_version);

/// Leaf keys of the scene schema, in schema order (from the canonical text of a default scene).
const std::vector<std::string>& scene_keys();

} // namespace gs::study
