// The named per-run observables (docs/analysis.md, "One run"): one table of what a RunAnalysis
// can be asked for by name, numbers (continuous responses: indicators, order parameters, wall
// flow, ledger rates) or categories (regimes). `study analyze --kind sensitivity-global`'s
// responses, `study`'s refinement responses and any later calibration or emulator read a run's
// responses through it, so a new observable named here is available to all of them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/run/run_analysis.hpp"

namespace gs::analysis {

struct Observable {
    enum class Type { number, category };
    /// What it is computed from: the field (and its columns, stream function, topology), the
    /// energy ledger, or other run-file attributes.
    enum class Source { field, ledger, file };
    std::string name; // as written in `responses:` and as a responses.csv column
    Type type = Type::number;
    std::string description;                               // one line, with the unit
    double (*number)(const RunAnalysis&) = nullptr;        // Type::number: NaN when none
    std::string (*category)(const RunAnalysis&) = nullptr; // Type::category: "" when none
    Source source = Source::field;
};

/// Every observable, in the order the response error messages list them.
const std::vector<Observable>& observables();

/// The observable named `name`, or nullptr.
const Observable* find_observable(std::string_view name);

/// "S, R, D, ..." (every name, in table order).
std::string observable_names();

/// A run's value of a numeric observable; throws gs::InputError naming it when it is not a
/// numeric observable.
double observable_number(const RunAnalysis& a, std::string_view name);

/// A run's value as a text cell: a number the shortest %.15g-%.17g text that reads back as it
/// ("" when not finite), a category as it is ("" when undetermined by lack of data).
std::string observable_cell(const Observable& obs, const RunAnalysis& a);

} // namespace gs::analysis
