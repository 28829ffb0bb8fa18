// The analysis figures (docs/analysis.md, "Figures"), each a gnuplot script with its data files
// beside the PNG in the output folder so that it can be restyled and re-run:
//   fig1_fields     Fig. 1-like arrow plots of the seed-pooled field, gamma_n = base / 2^k
//   fig2_map        Fig. 2-like grey-scale maps (height x decreasing gamma_n) of u_x at the
//                   surface column and u_y at the bulk column, transitions marked
//   order_parameters the seed-pooled flow's order parameters against gamma_n (G_s, G_b with
//                   their bands, the cells' areas, the surface cells' depth, Q), the step-fit
//                   transitions marked; its data are topology.csv's numbers (level point)
//   fig_indicators  S and D against gamma_n (seeds and seed means with error bars)
//   fig_eta         eta against gamma_n: exact, paper formula, engine
//   fig_particles   one run's final particles coloured by radius or speed
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "analysis/report/results.hpp"

namespace gs::analysis {

/// A figure's files: its data files (name, text) and its gnuplot script, name.gp making name.png.
struct FigureFiles {
    std::string name;
    std::vector<std::pair<std::string, std::string>> data;
    std::string script;
};

/// The order-parameter figure of the groups' seed-pooled topology (GammaGroup::topo):
/// order_parameters.dat holds per gamma_n the numbers topology.csv writes for the point
/// (table_number, tables.hpp) and Q's propagated error (dominance_se, table.hpp); four panels
/// against log gamma_n, every transition the table marks on Panel::order drawn on each.
FigureFiles order_parameters_figure(const AnalysisResults& r);

/// Writes every figure's data and script into r.out_dir and, if gnuplot is usable (see
/// gnuplot_check; options.figures = false also skips), renders the PNGs. Sets
/// r.figures_made, r.figures, r.figures_note, r.figure_errors and adds the files to r.files.
void make_figures(AnalysisResults& r, std::ostream* log = nullptr);

} // namespace gs::analysis
