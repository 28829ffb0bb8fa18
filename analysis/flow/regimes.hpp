// The topology classifier (analysis/flow/topology.hpp) in the study analysis: its input
// from a run's field (the folded stream function of stream.hpp, its standard error from the
// blocks), the input of a seed-averaged point, and why the column indicators and the topology
// disagree about a run (docs/analysis.md, "Roll cells and regime").
#pragma once

#include <string>
#include <vector>

#include "analysis/fields/field.hpp"
#include "analysis/flow/indicators.hpp"
#include "analysis/flow/stream.hpp"
#include "analysis/flow/topology.hpp"
#include "analysis/options/options.hpp"

namespace gs::analysis {

/// The folded left half of f's closed stream function (stream.hpp) at the grid nodes, its
/// standard error from the block means and dof = blocks - 1, the surface folded onto the nodes.
/// Fields without face fluxes (older run files, kernel fields) have no block psi: then the
/// cell-centred fold of stream_pattern (unsmoothed) with the standard error from the flux errors
/// and dof = (median blocks over the bed's cells) - 1.
TopologyInput topology_input(const Field& f, const std::vector<double>& surface, double bottom);
/// The same from f's stream function sf = stream_of(f), computed once by the caller.
TopologyInput topology_input(const Field& f, const StreamFunction& sf,
                             const std::vector<double>& surface, double bottom);

/// A seed-averaged point from its runs' inputs (same lattice): psi the equal-weight mean, the
/// standard error sqrt(sum se_k^2) / n from the runs' blocks scaled by max(1, kappa), where
/// kappa^2 = sum over points of the seed-scatter variance (sd^2 / n) over the sum of the block
/// variances: the seeds' scatter sets the error wherever it exceeds the blocks', estimated over
/// the whole field so that its own uncertainty stays small; dof = sum of the runs' dof. The
/// surface is the mean. kappa is returned (NaN for one run).
TopologyInput pool_topology_inputs(const std::vector<const TopologyInput*>& runs, double& kappa);

/// Presence of one kind from the column indicators: "present", "absent" or "undetermined".
std::string column_presence(Presence p);

/// Empty if the column regime and the topology regime agree; otherwise the likely reason, e.g.
/// that the surface cell does not reach the column x = surface_x.
std::string regime_disagreement(const ColumnIndicators& ind, const Topology& t,
                                const AnalysisOptions& o);

} // namespace gs::analysis
