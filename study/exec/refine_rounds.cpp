// Replay of a refined sweep's rounds from its results folder, refine.csv (refine_rounds.hpp).
#include "study/exec/refine_rounds.hpp"

#include <algorithm>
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

std::string bracket_text(const Axis& axis, std::size_t count, const Bracket& b) {
    return std::string("[") + text::format_display(grid_point_value(axis, count, b.lo)) + ", " +
           text::format_display(grid_point_value(axis, count, b.hi)) + "] (width " +
           text::format_display(b.width) + ")";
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
    std::vector<std::vector<std::size_t>> runs_of; // per point: its runs (indices), in order
    // Appends the runs of replicas [from, to) of the points `ks` (a round's): those of the sweep
    // with the axis listing these points and `to` replicas, so each run is the one it is in a
    // grid (the replica index enters the seed), numbered after every earlier round's runs.
    const auto add_runs = [&](const std::vector<std::size_t>& ks, int from, int to) {
        Sweep s2 = sw;
        s2.refine.reset();
        s2.replicas = to;
        Axis& a2 = s2.groups.front().axes.front();
        a2.values.clear();
        for (std::size_t k : ks)
            a2.values.push_back({r.points[k].text, false});
        const Expansion e = expand_design(s2);
        runs_of.resize(r.points.size());
        for (const DesignRow& row : e.rows) {
            RunSpec run = e.runs[row.run];
            if (run.replica < from) continue;
            const std::size_t k = ks[row.point];
            run.index = r.expansion.runs.size();
            r.expansion.rows.push_back({run.index, "", k});
            runs_of[k].push_back(run.index);
            r.expansion.runs.push_back(std::move(run));
        }
        for (std::size_t k : ks)
            r.points[k].replicas = to;
    };
    std::vector<std::size_t> grid;
    for (std::size_t i = 0; i < count; ++i) {
        RefinedPoint p;
        p.at = {i, 0};
        p.value = grid_point_value(axis, count, p.at);
        p.text = axis.values[i].text;
        grid.push_back(r.points.size());
        r.points.push_back(p);
    }
    add_runs(grid, 0, sw.replicas);
    const auto files_of = [&](std::size_t k) {
        std::vector<std::string> files;
        for (std::size_t i : runs_of[k]) {
            const RunSpec& run = r.expansion.runs[i];
            if (dir.probe(run.id).state == RunState::done) files.push_back(dir.run_file(run.id));
        }
        return files;
    };
    for (;;) {
        // Each point's runs and their states.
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
        if (!plan.add.empty()) {
            std::vector<std::size_t> ks;
            for (const GridPoint& g : plan.add) {
                RefinedPoint p;
                p.at = g;
                p.value = grid_point_value(axis, count, g);
                p.text = text::format_display(p.value);
                p.round = r.rounds;
                ks.push_back(r.points.size());
                r.points.push_back(p);
            }
            add_runs(ks, 0, sw.replicas);
            ++r.rounds;
            continue;
        }
        // Bisection has nothing to add: top up the undecided bracket ends.
        TopUpPlan top;
        if (rf.replicas > sw.replicas) {
            std::vector<EndState> ends;
            for (std::size_t k = 0; k < r.points.size(); ++k) {
                const RefinedPoint& p = r.points[k];
                const bool end =
                    std::any_of(plan.all.begin(), plan.all.end(),
                                [&](const Bracket& b) { return b.lo == p.at || b.hi == p.at; });
                if (!end) continue;
                // Only an end that may be topped up asks the response (it reads the run files).
                const bool decided = p.replicas >= rf.replicas ||
                                     (response->decided && response->decided(files_of(k), sw));
                ends.push_back({p.at, p.replicas, decided});
            }
            top = plan_topup(plan.all, ends, rf.replicas, r.expansion.runs.size(), rf.max_runs);
            if (!top.add.empty()) {
                std::vector<std::size_t> ks;
                for (const GridPoint& g : top.add)
                    for (std::size_t k = 0; k < r.points.size(); ++k)
                        if (r.points[k].at == g) ks.push_back(k);
                // One call per replica count the points have now (all the sweep's, usually).
                std::map<int, std::vector<std::size_t>> by_from;
                for (std::size_t k : ks)
                    by_from[r.points[k].replicas].push_back(k);
                for (const auto& [from, group] : by_from)
                    add_runs(group, from, rf.replicas);
                for (std::size_t k : ks) {
                    r.points[k].topup_round = r.rounds;
                    r.points[k].classified = false; // classified again from all its replicas
                }
                r.topped_up += ks.size();
                ++r.rounds;
                continue;
            }
        }
        std::string list;
        for (const Bracket& b : plan.all)
            list += (list.empty() ? "" : ", ") + bracket_text(axis, count, b);
        const std::string where = plan.all.empty()
                                      ? "no neighbours of different " + rf.response + " classes"
                                      : "brackets " + list;
        const std::string topped = rf.replicas > sw.replicas
                                       ? std::string("; ") + std::to_string(r.topped_up) +
                                             " bracket end" + (r.topped_up == 1 ? "" : "s") +
                                             " topped up to " + std::to_string(rf.replicas) +
                                             " replicas"
                                       : "";
        if (plan.kept_out > 0 || top.kept_out > 0) {
            r.state = "budget";
            r.detail =
                std::string("the next round would exceed max_runs ") + std::to_string(rf.max_runs) +
                " (" +
                (plan.kept_out > 0
                     ? std::to_string(plan.kept_out) + " brackets still wider than " +
                           text::format_display(rf.width)
                     : std::to_string(top.kept_out) + " undecided bracket ends not topped up") +
                "); " + where + topped;
        } else if (plan.stuck > 0) {
            r.state = "stuck";
            r.detail = std::to_string(plan.stuck) + " brackets wider than " +
                       text::format_display(rf.width) +
                       " have an undecided midpoint (its runs failed or gave no class); " + where +
                       topped;
        } else {
            r.state = "converged";
            r.detail = std::string("every bracket is at most ") + text::format_display(rf.width) +
                       " wide; " + where + topped;
        }
        return r;
    }
}

std::string refine_csv(const Sweep& sw, const RefineRounds& r) {
    const Refine& rf = *sw.refine;
    const Axis& axis = sw.groups.front().axes.front();
    std::ostringstream s;
    s << "# refine.csv: the rounds of a refined sweep (docs/studies.md, \"Refining a boundary\")\n"
      << "# refine: axis " << rf.axis << " ("
      << (axis.form == AxisForm::logspace ? "logspace, width in ln" : "linspace") << " ["
      << text::format_display(axis.first) << ", " << text::format_display(axis.last) << ", "
      << axis.values.size() << "]), response " << rf.response << ", width "
      << text::format_display(rf.width) << ", max_runs " << rf.max_runs << ", replicas "
      << sw.replicas;
    if (rf.replicas > 0) s << " (bracket ends topped up to " << rf.replicas << ")";
    s << "\n"
      << "# state: " << r.state << ": " << r.detail << "\n"
      << "round,value,depth,index,class,runs,done,failed" << (rf.replicas > 0 ? ",topup_round" : "")
      << "\n";
    for (const RefinedPoint& p : r.points) {
        s << p.round << "," << p.text << "," << p.at.depth << "," << p.at.index << ","
          << (p.classified ? (p.cls.empty() ? "undecided" : p.cls) : "") << "," << p.runs << ","
          << p.done << "," << p.failed;
        if (rf.replicas > 0) s << "," << (p.topup_round < 0 ? "" : std::to_string(p.topup_round));
        s << "\n";
    }
    return s.str();
}

std::vector<std::string> refine_status(const std::string& root) {
    const fs::path f = fs::path(root) / kRefineCsv;
    std::ifstream in(f);
    if (!in) return {};
    std::vector<std::string> out;
    // round -> points added, their values; points topped up, their values
    std::map<int, std::pair<std::size_t, std::string>> rounds, topups;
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
        if (cells.size() >= 9 && !cells[8].empty()) {
            auto& [tn, tvalues] = topups[std::atoi(cells[8].c_str())];
            ++tn;
            tvalues += (tvalues.empty() ? "" : ", ") + cells[1] + " (" +
                       (cells[4].empty() ? "" : cells[4] + ", ") + cells[5] + " runs)";
        }
    }
    for (const auto& [round, nv] : topups)
        rounds.try_emplace(round, 0, "");
    for (const auto& [round, nv] : rounds) {
        const auto t = topups.find(round);
        if (t != topups.end())
            out.push_back(std::string("round ") + std::to_string(round) + ": topped up " +
                          std::to_string(t->second.first) + " point" +
                          (t->second.first == 1 ? "" : "s") + ": " + t->second.second);
        if (nv.first > 0 || t == topups.end())
            out.push_back(std::string("round ") + std::to_string(round) + ": " +
                          std::to_string(nv.first) + " point" + (nv.first == 1 ? "" : "s") +
                          (nv.second.empty() ? "" : ": " + nv.second));
    }
    return out;
}

} // namespace gs::study
