// Refinement planner and response registry (refine.hpp).
#include "study/sweep/refine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace gs::study {

namespace {

std::map<std::string, RefineResponse>& registry() {
    static std::map<std::string, RefineResponse> r;
    return r;
}

/// The point at depth `d` (>= p.depth): its index there.
std::uint64_t index_at(const GridPoint& p, int d) {
    return p.index << (d - p.depth);
}

GridPoint normalised(GridPoint p) {
    while (p.depth > 0 && p.index % 2 == 0) {
        p.index /= 2;
        --p.depth;
    }
    return p;
}

bool before(const GridPoint& a, const GridPoint& b) {
    const int d = std::max(a.depth, b.depth);
    return index_at(a, d) < index_at(b, d);
}

} // namespace

void register_response(RefineResponse r) {
    std::string name = r.name;
    registry()[name] = std::move(r);
}

const RefineResponse* find_response(const std::string& name) {
    const auto it = registry().find(name);
    return it == registry().end() ? nullptr : &it->second;
}

std::vector<std::string> response_names() {
    std::vector<std::string> out;
    for (const auto& [k, v] : registry())
        out.push_back(k);
    return out;
}

std::string sign_class(double mean) {
    if (!std::isfinite(mean)) return "";
    return mean > 0 ? "+" : mean < 0 ? "-" : "0";
}

double grid_position(const GridPoint& p, std::size_t count) {
    const double cells = static_cast<double>(count - 1) * std::ldexp(1.0, p.depth);
    return static_cast<double>(p.index) / cells;
}

double grid_point_value(const Axis& axis, std::size_t count, const GridPoint& p) {
    const std::size_t fine = (count - 1) * (std::size_t{1} << p.depth) + 1;
    return grid_value(axis.form, axis.first, axis.last, fine, static_cast<std::size_t>(p.index));
}

GridPoint grid_midpoint(const GridPoint& a, const GridPoint& b) {
    const int d = std::max(a.depth, b.depth) + 1;
    return normalised({(index_at(a, d) + index_at(b, d)) / 2, d});
}

double bracket_width(const Axis& axis, std::size_t count, const GridPoint& a, const GridPoint& b) {
    const double va = grid_point_value(axis, count, a), vb = grid_point_value(axis, count, b);
    return axis.form == AxisForm::logspace ? std::abs(std::log(vb / va)) : std::abs(vb - va);
}

RoundPlan plan_round(const Axis& axis, std::size_t count, std::vector<ClassedPoint> points,
                     double width, std::size_t runs_so_far, int replicas, std::size_t max_runs) {
    RoundPlan plan;
    std::sort(points.begin(), points.end(),
              [](const ClassedPoint& a, const ClassedPoint& b) { return before(a.at, b.at); });
    const ClassedPoint* prev = nullptr;
    for (const ClassedPoint& p : points) {
        if (p.cls.empty()) continue; // undecided: not a bracket end
        if (prev && prev->cls != p.cls) {
            Bracket b{prev->at, p.at, bracket_width(axis, count, prev->at, p.at)};
            plan.all.push_back(b);
            // A bracket whose midpoint would be deeper than the limit is as narrow as the
            // representation allows (2^-40 of a grid interval): left as it is.
            if (b.width > width && std::max(b.lo.depth, b.hi.depth) < kMaxRefineDepth)
                plan.open.push_back(b);
        }
        prev = &p;
    }
    // Widest first; equal widths in axis order (stable sort of the axis-ordered list).
    std::vector<const Bracket*> order;
    for (const Bracket& b : plan.open)
        order.push_back(&b);
    std::stable_sort(order.begin(), order.end(),
                     [](const Bracket* a, const Bracket* b) { return a->width > b->width; });
    const std::size_t per = static_cast<std::size_t>(std::max(1, replicas));
    std::size_t runs = runs_so_far;
    for (const Bracket* b : order) {
        const GridPoint mid = grid_midpoint(b->lo, b->hi);
        if (std::any_of(points.begin(), points.end(),
                        [&](const ClassedPoint& p) { return p.at == mid; })) {
            // Its midpoint was run and is undecided (every run failed, or no class): bisecting
            // again would propose it again.
            ++plan.stuck;
            continue;
        }
        if (runs + per > max_runs) {
            ++plan.kept_out;
            continue;
        }
        runs += per;
        plan.add.push_back(mid);
    }
    std::sort(plan.add.begin(), plan.add.end(), before);
    return plan;
}

TopUpPlan plan_topup(const std::vector<Bracket>& brackets, const std::vector<EndState>& ends,
                     int target, std::size_t runs_so_far, std::size_t max_runs) {
    TopUpPlan plan;
    std::vector<const Bracket*> order;
    for (const Bracket& b : brackets)
        order.push_back(&b);
    std::stable_sort(order.begin(), order.end(),
                     [](const Bracket* a, const Bracket* b) { return a->width > b->width; });
    std::vector<GridPoint> seen;
    std::size_t runs = runs_so_far;
    for (const Bracket* b : order)
        for (const GridPoint& g : {b->lo, b->hi}) {
            if (std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
            seen.push_back(g);
            const auto e = std::find_if(ends.begin(), ends.end(),
                                        [&](const EndState& s) { return s.at == g; });
            if (e == ends.end() || e->decided || e->replicas >= target) continue;
            const std::size_t more = static_cast<std::size_t>(target - e->replicas);
            if (runs + more > max_runs) {
                ++plan.kept_out;
                continue;
            }
            runs += more;
            plan.runs += more;
            plan.add.push_back(g);
        }
    std::sort(plan.add.begin(), plan.add.end(), before);
    return plan;
}

} // namespace gs::study
