// Analysis options (docs/analysis.md, "Options"): defaults, the `analysis:` block of a study's
// sweep.yaml (read by analysis/cli/options.hpp), and command-line flags, applied in that order;
// each option remembers where its value came from, and the resolved list is written into every
// output. The lowest layer of the analysis above its fields: every stage reads its options here.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/fields/kernel.hpp"
#include "engine/scene/scene.hpp"

namespace gs::analysis {

struct AnalysisOptions {
    double cell = 0;               // cm; 0: as stored (binning) or the stored cell (kernel)
    double bulk_x = -1;            // cm, bulk-roll column; < 0: 0.1 x width (x = 10 for L = 100)
    double surface_x = -1;         // cm, surface-roll column; < 0: 0.3 x width (x = 30)
    double column_width = 2.0;     // cm (about one grain diameter, docs/model.md §5.3)
    double bottom = 6.0;           // cm, boundary layer excluded (docs/model.md §5.1)
    double surface_band = 4.0;     // cm, top band of S; D stops this far below the surface
    double surface_fraction = 0.5; // surface: phi falls below this fraction of its bulk value
    double significance = 2.0;     // k standard errors for presence
    int bootstrap = 1000;          // resamples
    std::uint64_t bootstrap_seed = 1;
    KernelSpec kernel;          // type none = binning (the paper's method, default)
    double psi_threshold = 0.2; // pattern cells: |psi_f| > this fraction of max |psi_f|
    int psi_min_cells = 3;
    double psi_significance = 3.0; // pattern cells: extremum > this many standard errors
    bool figures = true;
    std::string particles_colour = "radius"; // radius | speed
    std::string particles_run;               // run id for the particle picture ("" = auto)
    double fig1_base = 1e4;                  // Fig. 1 frames gamma_n = base / 2^k
    int fig1_count = 9;                      // k = 0 .. count - 1
    double fig1_min_phi = 0.5; // Fig. 1: cells below this x the bed's median solid fraction masked
    std::string units = "interval"; // figures: "interval" (cm per snapshot) | "cm/s"
    std::string kind = "damping"; // the gamma_n study; "accuracy": integrator x dt; "sensitivity";
                                  // "stability"; "sensitivity-global": a sampled design
    std::vector<std::string> responses; // sensitivity-global: response names (empty: defaults)
    std::string gsa_method;             // sensitivity-global: morris | saltelli | rank | ""
    double gsa_confidence = 0.95;       // sensitivity-global: level of the intervals
    int gsa_levels = 0;                 // Morris levels; 0: the sweep's sample.levels, else 4
    int class_bins = 4;                 // categorical responses: quantile bins per factor
    std::string rank_by;                // class map: the response ranking the factors
    std::string sequence_axis; // sensitivity-global: target sequence axis ("" = first grid key)
    std::string sequence_response = "regime";  // sensitivity-global: its categorical response
    std::vector<double> sequence_values;       // its axis values (empty: no target sequence)
    std::vector<std::string> sequence_classes; // its class at each value
    std::vector<std::string> axes; // phase-map: the two axis keys (empty: sweep's varied)
    double phase_level = 0.95;     // phase-map: two-sided level of the wall-flow class
    std::string collisions;        // accuracy: the collision study's folder ("" = none)
    // Shorter averaging and fewer seeds read from a study (docs/analysis.md, "Convergence"):
    // the first `blocks` averaging blocks of every run (0: the whole window) and, at every
    // gamma_n, the runs of replicas 0 .. seeds - 1 (0: all).
    int blocks = 0;
    int seeds = 0;
    // convergence: the block counts and seed counts crossed (empty: a quarter, a half and all
    // of what the study has).
    std::vector<int> convergence_blocks, convergence_seeds;
    std::string sweep; // expected sweep name ("" = sweep.yaml / majority)
    std::string out;   // output folder ("" = DIR/analysis)

    /// Where each option's value came from: "default", "<sweep file>:<line>", "flag".
    std::map<std::string, std::string> source;
};

/// Fills scene-dependent defaults (columns at 0.1 and 0.3 of the width, kernel cutoff for Lucy)
/// and checks ranges; throws gs::InputError naming the option.
void resolve_options(AnalysisOptions& o, const engine::Scene& scene);

/// (name, value) of every option, resolved, for output headers and transitions.json.
std::vector<std::pair<std::string, std::string>> option_list(const AnalysisOptions& o);

/// "name=value (source); ..." on one line.
std::string option_line(const AnalysisOptions& o);

/// True for the analysis kinds: damping, accuracy, sensitivity, stability, sensitivity-global,
/// phase-map.
bool known_kind(const std::string& kind);

/// Whole numbers 1 .. 1e6 (convergence.blocks, convergence.seeds), or nullopt if any item is
/// not one.
std::optional<std::vector<int>> parse_counts(const std::vector<std::string>& items);

/// "a, b,c" -> {"a", "b", "c"} (spaces around names trimmed, empty names dropped).
std::vector<std::string> split_names(const std::string& text);

} // namespace gs::analysis
