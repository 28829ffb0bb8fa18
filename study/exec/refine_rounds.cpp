// Replay of a refined sweep's rounds from its results folder, refine.csv (refine_rounds.hpp).
#include "study/exec/refine_rounds.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/io/layout.hpp"
#include "engine/text/number.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace {

std::string num(double v) {
    return text::format_display(v);
}

std::string bracket_text(const Axis& axis, std::size_t count, const Bracket& b) {
    return std::string("[") + num(grid_point_value(axis, count, b.lo)) + ", " +
           num(grid_point_value(axis, count, b.hi)) + "] (width " + num(b.width) + ")";
}

} // namespace

RefineRounds replay_refinement(const Sweep& sw, const ResultsDir& dir) {
    const Refine& rf = *sw.refine;
    const RefineResponse* response = find_response(rf.response);
    if (!response)
        throw InputError(sw.file + ":" + std::to_string(rf.response_line) +
                         ": refine key 'response': unknown response '" + rf.response + "'");
    const Axis& axis = sw.groups.front().axes.front();
    const std::size_t count = axis.values.size();
    RefineRounds r;
    for (std::size_t i = 0; i < count; ++i) {
        RefinedPoint p;
        p.at = {i, 0};
        p.value = grid_point_value(axis, count, p.at);
        p.text = axis.values[i].text;
        r.points.push_back(p);
    }
    for (;;) {
        Sweep s2 = sw;
        s2.refine.reset();
        Axis& a2 = s2.groups.front().axes.front();
        a2.values.clear();
        for (const RefinedPoint& p : r.points)
            a2.values.push_back({p.text, false});
        r.expansion = expand_design(s2);
        // Each point's runs and their states.
        std::vector<std::vector<std::size_t>> runs_of(r.points.size());
        for (const DesignRow& row : r.expansion.rows)
            runs_of[row.point].push_back(row.run);
        bool all_finished = true;
        for (std::size_t k = 0; k < r.points.size(); ++k) {
            RefinedPoint& p = r.points[k];
            p.runs = runs_of[k].size();
            p.done = p.failed = 0;
            std::vector<std::string> files;
            for (std::size_t i : runs_of[k]) {
                const RunSpec& run = r.expansion.runs[i];
                const RunState st = dir.probe(run.id).state;
                if (st == RunState::done) {
                    ++p.done;
                    files.push_back(dir.run_file(run.id));
                }
                if (st == RunState::failed) ++p.failed;
            }
            if (p.done + p.failed < p.runs) {
                all_finished = false;
                continue;
            }
            if (!p.classified) {
                p.cls = files.empty() ? "" : response->classify(files, sw);
                p.classified = true;
            }
        }
        if (!all_finished) {
            r.state = "running";
            r.detail =
                std::string("round ") + std::to_string(r.rounds - 1) + " has runs not finished";
            return r;
        }
        std::vector<ClassedPoint> cps;
        for (const RefinedPoint& p : r.points)
            cps.push_back({p.at, p.cls});
        const RoundPlan plan = plan_round(axis, count, cps, rf.width, r.expansion.runs.size(),
                                          sw.replicas, rf.max_runs);
        r.brackets = plan.all;
        if (plan.add.empty()) {
            std::string list;
            for (const Bracket& b : plan.all)
                list += (list.empty() ? "" : ", ") + bracket_text(axis, count, b);
            const std::string where = plan.all.empty()
                                          ? "no neighbours of different " + rf.response + " classes"
                                          : "brackets " + list;
            if (plan.kept_out > 0) {
                r.state = "budget";
                r.detail = std::string("the next round would exceed max_runs ") +
                           std::to_string(rf.max_runs) + " (" + std::to_string(plan.kept_out) +
                           " brackets still wider than " + num(rf.width) + "); " + where;
            } else if (plan.stuck > 0) {
                r.state = "stuck";
                r.detail = std::to_string(plan.stuck) + " brackets wider than " + num(rf.width) +
                           " have an undecided midpoint (its runs failed or gave no class); " +
                           where;
            } else {
                r.state = "converged";
                r.detail =
                    std::string("every bracket is at most ") + num(rf.width) + " wide; " + where;
            }
            return r;
        }
        for (const GridPoint& g : plan.add) {
            RefinedPoint p;
            p.at = g;
            p.value = grid_point_value(axis, count, g);
            p.text = num(p.value);
            p.round = r.rounds;
            r.points.push_back(p);
        }
        ++r.rounds;
    }
}

std::string refine_csv(const Sweep& sw, const RefineRounds& r) {
    const Refine& rf = *sw.refine;
    const Axis& axis = sw.groups.front().axes.front();
    std::ostringstream s;
    s << "# refine.csv: the rounds of a refined sweep (docs/studies.md, \"Refining a boundary\")\n"
      << "# refine: axis " << rf.axis << " ("
      << (axis.form == AxisForm::logspace ? "logspace, width in ln" : "linspace") << " ["
      << num(axis.first) << ", " << num(axis.last) << ", " << axis.values.size() << "]), response "
      << rf.response << ", width " << num(rf.width) << ", max_runs " << rf.max_runs << ", replicas "
      << sw.replicas << "\n"
      << "# state: " << r.state << ": " << r.detail << "\n"
      << "round,value,depth,index,class,runs,done,failed\n";
    for (const RefinedPoint& p : r.points)
        s << p.round << "," << p.text << "," << p.at.depth << "," << p.at.index << ","
          << (p.classified ? (p.cls.empty() ? "undecided" : p.cls) : "") << "," << p.runs << ","
          << p.done << "," << p.failed << "\n";
    return s.str();
}

std::vector<std::string> refine_status(const std::string& root) {
    const fs::path f = fs::path(root) / kRefineCsv;
    std::ifstream in(f);
    if (!in) return {};
    std::vector<std::string> out;
    std::map<int, std::pair<std::size_t, std::string>> rounds; // round -> points, values
    std::string line;
    bool header = false;
    while (std::getline(in, line)) {
        if (line.starts_with("# refine:") || line.starts_with("# state:")) {
            out.push_back(line.substr(2));
            continue;
        }
        if (line.empty() || line[0] == '#') continue;
        if (!header) {
            header = true;
            continue;
        }
        std::vector<std::string> cells;
        std::stringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');)
            cells.push_back(c);
        if (cells.size() < 5) continue;
        const int round = std::atoi(cells[0].c_str());
        auto& [n, values] = rounds[round];
        ++n;
        if (round > 0)
            values += (values.empty() ? "" : ", ") + cells[1] +
                      (cells[4].empty() ? "" : " (" + cells[4] + ")");
    }
    for (const auto& [round, nv] : rounds)
        out.push_back(std::string("round ") + std::to_string(round) + ": " +
                      std::to_string(nv.first) + " point" + (nv.first == 1 ? "" : "s") +
                      (nv.second.empty() ? "" : ": " + nv.second));
    return out;
}

} // namespace gs::study
