// study run (sweeps), --dry-run and study status (runner.hpp).
#include "study/exec/runner.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "engine/core/errors.hpp"
#include "engine/io/layout.hpp"
#include "study/exec/local.hpp"
#include "study/exec/mpi.hpp"
#include "study/exec/refine_rounds.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace layout = engine::layout;

namespace {

/// Prints rows as left-aligned columns separated by two spaces.
void print_table(const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> width;
    for (const auto& r : rows)
        for (std::size_t c = 0; c < r.size(); ++c) {
            width.resize(std::max(width.size(), r.size()));
            width[c] = std::max(width[c], r[c].size());
        }
    for (const auto& r : rows) {
        std::string line;
        for (std::size_t c = 0; c < r.size(); ++c) {
            line += r[c];
            if (c + 1 < r.size()) line.append(width[c] - r[c].size() + 2, ' ');
        }
        std::printf("%s\n", line.c_str());
    }
}

std::string seconds_text(double s) {
    char buf[64];
    if (s < 120)
        std::snprintf(buf, sizeof buf, "%.1f s", s);
    else
        std::snprintf(buf, sizeof buf, "%.1f s (%s)", s, format_clock(s).c_str());
    return buf;
}

/// One results folder: nullopt if it has no index.csv, else whether every run is done.
std::optional<bool> summarize(const std::string& root) {
    std::error_code ec;
    if (!fs::exists(fs::path(root) / layout::kIndexCsv, ec)) return std::nullopt;
    const Index idx = read_index(root);
    const ResultsDir dir(root);
    std::size_t count[4] = {0, 0, 0, 0};
    double wall_done = 0, wall_failed = 0;
    std::vector<std::pair<const IndexRow*, RunRecord>> failed, lost;
    std::set<std::string> listed;
    for (const IndexRow& row : idx.rows) {
        listed.insert(row.id);
        RunRecord rec = dir.probe(row.id);
        if (rec.state == RunState::failed && rec.error.empty()) rec.error = row.record.error;
        ++count[static_cast<int>(rec.state)];
        if (std::isfinite(rec.wall_seconds)) {
            if (rec.state == RunState::done) wall_done += rec.wall_seconds;
            if (rec.state == RunState::failed) wall_failed += rec.wall_seconds;
        }
        if (rec.state == RunState::failed) failed.emplace_back(&row, rec);
        // A pending run with an error in index.csv was lost with its MPI rank.
        if (rec.state == RunState::pending && !row.record.error.empty())
            lost.emplace_back(&row, RunRecord{rec.state, rec.wall_seconds, row.record.error});
    }
    const std::string owner = owner_name(root);
    std::printf("%s: sweep '%s', %zu runs\n", root.c_str(), owner.c_str(), idx.rows.size());
    std::printf("  done %zu, failed %zu, running %zu, pending %zu\n",
                count[static_cast<int>(RunState::done)], count[static_cast<int>(RunState::failed)],
                count[static_cast<int>(RunState::running)],
                count[static_cast<int>(RunState::pending)]);
    std::printf("  wall time %s summed over runs (done %s, failed %s)\n",
                seconds_text(wall_done + wall_failed).c_str(), seconds_text(wall_done).c_str(),
                seconds_text(wall_failed).c_str());
    auto list = [&](const char* title, const auto& rows) {
        if (rows.empty()) return;
        std::printf("  %s:\n", title);
        for (const auto& [row, rec] : rows) {
            std::string label;
            for (std::size_t k = 0; k < idx.keys.size(); ++k)
                label += idx.keys[k] + "=" + row->params[k] + " ";
            std::printf("    %s  %sreplica=%s: %s\n", row->id.c_str(), label.c_str(),
                        row->replica.c_str(), rec.error.c_str());
        }
    };
    for (const std::string& line : refine_status(root))
        std::printf("  %s\n", line.c_str());
    list("failed runs", failed);
    list("lost runs (pending: the next `study run` computes them)", lost);
    std::size_t others = 0;
    for (const auto& e : fs::directory_iterator(fs::path(root) / layout::kRunsDir, ec))
        if (e.is_directory() && !listed.contains(e.path().filename().string())) ++others;
    if (others > 0)
        std::printf("  %zu other run folder%s in runs/ (not in the current sweep: an earlier "
                    "version of it)\n",
                    others, others == 1 ? "" : "s");
    return count[static_cast<int>(RunState::done)] == idx.rows.size();
}

} // namespace

int run_sweep(const RunRequest& req) {
    if (launcher_size() > 1) return run_mpi(req);
    const int jobs = req.jobs > 0 ? req.jobs : available_cores();
    // A refined sweep: round after round, each prepared afresh from the folder (so its runs are
    // planned from what is on disk, whoever computed it), until the refinement has finished or a
    // round cannot (its other runs belong to other shards or runners).
    int status = 0;
    std::size_t last_runs = 0;
    for (bool first = true;; first = false) {
        Prepared p = prepare(req);
        if (p.refine && !first && (p.refine->finished() || p.runs.size() == last_runs)) {
            write_file_atomic((fs::path(p.dir.root()) / kRefineCsv).string(),
                              refine_csv(p.sweep, *p.refine));
            if (!req.quiet) {
                if (p.refine->finished())
                    std::printf("refinement %s after %d round%s: %s\n", p.refine->state.c_str(),
                                p.refine->rounds, p.refine->rounds == 1 ? "" : "s",
                                p.refine->detail.c_str());
                else
                    std::printf("refinement: %s (runs of other shards or runners); the next "
                                "`study run` continues it\n",
                                p.refine->detail.c_str());
            }
            return status;
        }
        last_runs = p.runs.size();
        Session session(p, req, "local", jobs);
        const std::vector<std::size_t> todo = session.begin();
        const bool complete = run_local(session, todo, jobs);
        status = session.end(!complete);
        if (!p.refine || !complete) return status;
        if (p.refine->finished()) {
            if (!req.quiet)
                std::printf("refinement %s after %d round%s: %s\n", p.refine->state.c_str(),
                            p.refine->rounds, p.refine->rounds == 1 ? "" : "s",
                            p.refine->detail.c_str());
            return status;
        }
    }
}

int dry_run(const RunRequest& req) {
    if (launcher_size() > 1 && launcher_rank() != 0) return 0;
    const Prepared p = prepare(req);
    const Sweep& s = p.sweep;
    std::printf("%s: %s, scene %s, master seed %llu -> %s\n", s.name.c_str(), runs_text(p).c_str(),
                s.scene_file.c_str(), static_cast<unsigned long long>(s.seed),
                p.dir.root().c_str());
    if (p.refine)
        std::printf("refinement of %s by %s: %d round%s so far, %s: %s\n", s.refine->axis.c_str(),
                    s.refine->response.c_str(), p.refine->rounds, p.refine->rounds == 1 ? "" : "s",
                    p.refine->state.c_str(), p.refine->detail.c_str());
    if (!p.shard.empty())
        std::printf("shard %s: %zu of the %zu runs\n", p.shard.c_str(), p.scope.size(),
                    p.runs.size());
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> head = {"index", "id", "state", "replica", "seed"};
    for (const std::string& k : s.keys())
        head.push_back(k);
    rows.push_back(head);
    std::size_t count[4] = {0, 0, 0, 0};
    for (const std::size_t i : p.scope) {
        const RunSpec& r = p.runs[i];
        const RunRecord rec = p.dir.probe(r.id);
        ++count[static_cast<int>(rec.state)];
        std::vector<std::string> row = {std::to_string(i), r.id, state_name(rec.state),
                                        std::to_string(r.replica), std::to_string(r.seed)};
        for (const auto& kv : r.params)
            row.push_back(RunSpec::display(kv.second));
        rows.push_back(row);
    }
    print_table(rows);
    const std::size_t failed = count[static_cast<int>(RunState::failed)];
    std::printf("%zu runs: %zu done, %zu failed, %zu running elsewhere, %zu to run%s (dry run: "
                "nothing written)\n",
                p.scope.size(), count[static_cast<int>(RunState::done)], failed,
                count[static_cast<int>(RunState::running)],
                count[static_cast<int>(RunState::pending)] + (req.retry_failed ? failed : 0),
                failed > 0 && !req.retry_failed ? " (failed runs rerun with --retry-failed)" : "");
    return 0;
}

int show_status(const std::string& dir, bool check) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(dir + ": no such folder (expected a results folder of `study run`)");
    if (const std::optional<bool> all_done = summarize(dir)) return check && !*all_done ? 1 : 0;
    std::vector<std::string> subs;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_directory() && fs::exists(e.path() / layout::kIndexCsv, ec))
            subs.push_back(e.path().string());
    std::sort(subs.begin(), subs.end());
    if (subs.empty())
        throw InputError(dir + ": no index.csv here or in its subfolders (expected a results "
                               "folder of `study run <sweep>`)");
    bool all_done = true;
    for (const std::string& s : subs)
        all_done = *summarize(s) && all_done;
    return check && !all_done ? 1 : 0;
}

} // namespace gs::study
