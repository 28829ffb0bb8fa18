// Target sequences (docs/analysis.md, "Target sequence"): in a sampled design crossed with a grid
// axis (e.g. gamma_n), each sample point has one class of a categorical response (a regime) at
// every value of the axis; this scores each point's sequence of classes against a target
// sequence, such as the paper's "bulk rolls only at 1e4, coexisting at 2000 and 200, surface rolls
// only at 50", and ranks the points from the closest.
#pragma once

#include <string>
#include <vector>

#include "analysis/gsa/tables.hpp"

namespace gs::analysis::gsa {

struct SequenceSpec {
    std::string axis;                 // a grid column of the design (e.g. material.gamma_n)
    std::string response = "regime";  // a categorical column of the response table
    std::vector<double> values;       // axis values of the target, in the order given
    std::vector<std::string> classes; // the target class at each value
};

/// One sample point: the design rows that differ only in the axis, the replica and the seed.
struct SequencePoint {
    int point = 0;                    // 1-based, in order of first appearance in the design
    std::vector<std::string> key;     // the point's values of SequenceResult::key_columns
    std::vector<std::string> classes; // per target value: the class, "" (no run with a class)
    std::vector<std::vector<std::string>> ids; // per target value: the design ids (replicas)
    int matches = 0;                           // values whose class equals the target's
    int distance = 0;                          // sum of class_distance over the target values
    int missing = 0;                           // values without a class (failed or missing runs)
};

struct SequenceResult {
    SequenceSpec spec;
    std::vector<std::string> key_columns; // design columns identifying a point
    std::vector<SequencePoint> points;    // ranked: distance, then matches (more first), point
    int full_matches = 0;                 // points whose every class equals the target's
};

/// The distance of an observed class from a target class: 0 when equal; on the ordinal scale
/// bulk rolls only (0) < coexisting (1) < surface rolls only (2) the difference of the ranks
/// when both are on it; 1 when one is not (none, unclear, undetermined, mixed); 2 for "" (no
/// class: the run failed or is missing), as far as two classes can be.
int class_distance(const std::string& observed, const std::string& target);

/// The class of several replicas of one point: the majority class; on a tie the tied classes
/// joined by " | " in sorted order ("mixed": at distance 1 from every ordinal class unless equal).
/// Empty cells are ignored; "" if none has a class.
std::string majority_class(const std::vector<std::string>& classes);

/// Scores every sample point. The design table as design.csv (id, seed, replica, block, grid
/// columns, factors); responses as responses.csv (id, then responses). Axis values match a
/// design cell within a relative 1e-9. Throws gs::InputError when the axis or response column is
/// missing, values and classes differ in length or are empty, or a target value is on no row.
SequenceResult score_sequences(const Table& design, const Table& responses,
                               const SequenceSpec& spec);

/// sequence.csv: rank, point, the key columns, class@<value> per target value, matches,
/// distance, missing, ids (the design ids, ';'-separated in target order).
std::string sequence_csv(const SequenceResult& r);

/// The report section: the target, the number of full matches, the closest `top` points with
/// their key values and classes.
std::string sequence_report(const SequenceResult& r, std::size_t top);

} // namespace gs::analysis::gsa
