// Analysis options (see options.hpp): scene-dependent defaults, range checks and the listing
// written into every output.
#include "analysis/options/options.hpp"

#include <cstdio>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis {

namespace {

std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

void check(bool ok, const std::string& what) {
    if (!ok) throw InputError("analysis option " + what);
}

} // namespace

void resolve_options(AnalysisOptions& o, const engine::Scene& s) {
    const double w = s.container.width;
    if (o.bulk_x < 0) o.bulk_x = 0.1 * w;
    if (o.surface_x < 0) o.surface_x = 0.3 * w;
    if (o.kernel.type == KernelType::lucy) o.kernel.cutoff = o.kernel.width;
    check(o.bulk_x > 0 && o.bulk_x < w, "columns.bulk_x: expected 0 < x < width (" + fmt(w) + ")");
    check(o.surface_x > 0 && o.surface_x < w,
          "columns.surface_x: expected 0 < x < width (" + fmt(w) + ")");
    check(o.column_width >= 0 && o.column_width < w, "columns.width: expected 0 <= width < box");
    check(o.cell >= 0, "cell: expected >= 0");
    check(o.bottom >= 0, "bottom: expected >= 0");
    check(o.surface_band > 0, "surface.band: expected > 0");
    check(o.surface_fraction > 0 && o.surface_fraction < 1, "surface.fraction: expected in (0, 1)");
    check(o.significance >= 0, "significance: expected >= 0");
    check(o.bootstrap >= 0 && o.bootstrap <= 1000000, "bootstrap.count: expected 0 .. 1e6");
    check(o.kernel.width >= 0, "kernel.width: expected > 0, or 0 for auto (from the cell)");
    check(o.kernel.cutoff >= 0, "kernel.cutoff: expected > 0, or 0 for auto (3 widths)");
    check(o.psi_threshold >= 0 && o.psi_threshold < 1, "pattern.threshold: expected in [0, 1)");
    check(o.psi_min_cells >= 1, "pattern.min_cells: expected >= 1");
    check(o.psi_significance >= 0, "pattern.significance: expected >= 0");
    check(o.particles_colour == "radius" || o.particles_colour == "speed",
          "particles.colour: expected radius or speed, got '" + o.particles_colour + "'");
    check(o.fig1_base > 0, "fig1.base: expected > 0");
    check(o.fig1_count >= 0 && o.fig1_count <= 30, "fig1.count: expected 0 .. 30");
    check(o.fig1_min_phi >= 0 && o.fig1_min_phi < 1, "fig1.min_phi: expected in [0, 1)");
    check(o.units == "interval" || o.units == "cm/s",
          "units: expected interval or cm/s, got '" + o.units + "'");
    check(o.gsa_confidence > 0 && o.gsa_confidence < 1, "gsa.confidence: expected in (0, 1)");
    check(o.gsa_levels == 0 || (o.gsa_levels >= 2 && o.gsa_levels % 2 == 0),
          "gsa.levels: expected an even number >= 2");
    check(o.class_bins >= 1 && o.class_bins <= 100, "classes.bins: expected 1 .. 100");
    check(o.blocks >= 0, "blocks: expected >= 0 (0: the whole averaging window)");
    check(o.seeds >= 0, "seeds: expected >= 0 (0: every seed)");
    check(o.blocks == 0 || o.kernel.type == KernelType::none,
          "blocks: the first blocks of a run are read from its binned field; a kernel field has "
          "no block means (use kernel.type none)");
    for (int b : o.convergence_blocks)
        check(b >= 1, "convergence.blocks: expected block counts >= 1");
    for (int n : o.convergence_seeds)
        check(n >= 2, "convergence.seeds: expected seed counts >= 2 (standard errors need two)");
    check(o.sequence_values.size() == o.sequence_classes.size(),
          "sequence.values and sequence.classes: expected lists of the same length, got " +
              std::to_string(o.sequence_values.size()) + " values and " +
              std::to_string(o.sequence_classes.size()) + " classes");
}

std::vector<std::pair<std::string, std::string>> option_list(const AnalysisOptions& o) {
    std::vector<std::pair<std::string, std::string>> out = {
        {"cell", o.cell > 0 ? fmt(o.cell) : "stored"},
        {"columns.bulk_x", fmt(o.bulk_x)},
        {"columns.surface_x", fmt(o.surface_x)},
        {"columns.width", fmt(o.column_width)},
        {"bottom", fmt(o.bottom)},
        {"surface.band", fmt(o.surface_band)},
        {"surface.fraction", fmt(o.surface_fraction)},
        {"significance", fmt(o.significance)},
        {"bootstrap.count", std::to_string(o.bootstrap)},
        {"bootstrap.seed", std::to_string(o.bootstrap_seed)},
        {"kernel.type", kernel_type_name(o.kernel.type)},
        {"kernel.width", o.kernel.width > 0 ? fmt(o.kernel.width) : "auto"},
        {"kernel.cutoff", o.kernel.cutoff > 0 ? fmt(o.kernel.cutoff) : "auto"},
        {"pattern.threshold", fmt(o.psi_threshold)},
        {"pattern.min_cells", std::to_string(o.psi_min_cells)},
        {"pattern.significance", fmt(o.psi_significance)},
        {"figures", o.figures ? "true" : "false"},
        {"particles.colour", o.particles_colour},
        {"particles.run", o.particles_run.empty() ? "auto" : o.particles_run},
        {"fig1.base", fmt(o.fig1_base)},
        {"fig1.count", std::to_string(o.fig1_count)},
        {"fig1.min_phi", fmt(o.fig1_min_phi)},
        {"units", o.units},
        {"kind", o.kind},
        {"collisions", o.collisions.empty() ? "(none)" : o.collisions},
        {"responses",
         [&] {
             std::string r;
             for (const std::string& n : o.responses)
                 r += (r.empty() ? "" : ",") + n;
             return r.empty() ? std::string("default") : r;
         }()},
        {"gsa.method", o.gsa_method.empty() ? "from the blocks" : o.gsa_method},
        {"gsa.confidence", fmt(o.gsa_confidence)},
        {"gsa.levels", o.gsa_levels > 0 ? std::to_string(o.gsa_levels) : "sweep"},
        {"classes.bins", std::to_string(o.class_bins)},
        {"classes.rank_by", o.rank_by.empty() ? "auto" : o.rank_by}};
    if (!o.sequence_values.empty()) {
        std::string v, c;
        for (std::size_t k = 0; k < o.sequence_values.size(); ++k) {
            v += (k ? ", " : "") + fmt(o.sequence_values[k]);
            c += (k ? ", " : "") + o.sequence_classes[k];
        }
        out.push_back({"sequence.axis", o.sequence_axis.empty() ? "auto" : o.sequence_axis});
        out.push_back({"sequence.response", o.sequence_response});
        out.push_back({"sequence.values", "[" + v + "]"});
        out.push_back({"sequence.classes", "[" + c + "]"});
    }
    // Listed only where they apply (other outputs unchanged).
    if (o.blocks > 0) out.emplace_back("blocks", std::to_string(o.blocks));
    if (o.seeds > 0) out.emplace_back("seeds", std::to_string(o.seeds));
    if (o.kind == "convergence") {
        const auto list = [](const std::vector<int>& v) {
            std::string t;
            for (int x : v) {
                if (!t.empty()) t += ',';
                t += std::to_string(x);
            }
            return t.empty() ? std::string("quarter,half,all") : t;
        };
        out.emplace_back("convergence.blocks", list(o.convergence_blocks));
        out.emplace_back("convergence.seeds", list(o.convergence_seeds));
    }
    if (o.kind == "phase-map") {
        std::string axes;
        for (const std::string& a : o.axes)
            axes += (axes.empty() ? "" : ",") + a;
        out.emplace_back("axes", axes.empty() ? std::string("sweep") : axes);
        out.emplace_back("level", fmt(o.phase_level));
    }
    return out;
}

std::string option_line(const AnalysisOptions& o) {
    std::string s;
    for (const auto& [k, v] : option_list(o)) {
        const auto it = o.source.find(k);
        s += (s.empty() ? "" : "; ") + k + "=" + v +
             (it != o.source.end() ? " (" + it->second + ")" : "");
    }
    return s;
}

bool known_kind(const std::string& kind) {
    return kind == "damping" || kind == "accuracy" || kind == "sensitivity" ||
           kind == "stability" || kind == "sensitivity-global" || kind == "phase-map" ||
           kind == "convergence";
}

std::optional<std::vector<int>> parse_counts(const std::vector<std::string>& items) {
    std::vector<int> out;
    for (const std::string& v : items) {
        const std::optional<text::Integer> i = text::parse_integer(v);
        if (!i || i->negative || i->magnitude < 1 || i->magnitude > 1000000) return std::nullopt;
        out.push_back(static_cast<int>(i->magnitude));
    }
    return out;
}

std::vector<std::string> split_names(const std::string& text) {
    std::vector<std::string> out;
    std::string cur;
    for (const char c : text + ",") {
        if (c == ',') {
            const auto a = cur.find_first_not_of(' '), b = cur.find_last_not_of(' ');
            if (a != std::string::npos) out.push_back(cur.substr(a, b - a + 1));
            cur.clear();
        } else {
            cur += c;
        }
    }
    return out;
}

} // namespace gs::analysis
