// Preparation, claims, records, index and summary of one `study run` (session.hpp).
#include "study/exec/session.hpp"

#include <sched.h>
#include <string.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "engine/core/errors.hpp"
#include "engine/io/layout.hpp"
#include "study/exec/design_table.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace layout = engine::layout;

void parse_shard(const std::string& text, int& k, int& n) {
    const std::size_t slash = text.find('/');
    auto number = [](const std::string& s, int& v) {
        if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
            return false;
        v = std::stoi(s);
        return true;
    };
    if (slash == std::string::npos || !number(text.substr(0, slash), k) ||
        !number(text.substr(slash + 1), n) || n < 1 || k >= n)
        throw InputError("--shard: expected K/N with 0 <= K < N (e.g. 0/4), got '" + text + "'");
}

int available_cores() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    return std::max(1u, std::thread::hardware_concurrency());
}

double epoch_now() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

Prepared prepare(const RunRequest& req) {
    Prepared p;
    p.sweep = load_sweep(req.input);
    p.dir = ResultsDir(req.out.empty() ? p.sweep.output : req.out);
    if (!req.out.empty())
        p.where = "--out " + req.out;
    else if (p.sweep.output_line > 0)
        p.where = p.sweep.file + ":" + std::to_string(p.sweep.output_line) + ": key 'output'";
    else
        p.where = p.sweep.file + ": default output folder (results/<name>)";
    p.dir.check_owner(p.sweep, p.where);
    Expansion e;
    if (p.sweep.refine) {
        p.refine = replay_refinement(p.sweep, p.dir);
        e = p.refine->expansion;
    } else if (p.sweep.calibrate) {
        p.calibrate = replay_calibration(p.sweep, p.dir.root());
        e = p.calibrate->expansion;
    } else {
        e = expand_design(p.sweep);
    }
    p.runs = std::move(e.runs);
    p.design = std::move(e.rows);
    // In expansion order, which a refined sweep keeps from round to round (each round's runs
    // after the earlier ones'), so a shard keeps its runs.
    for (std::size_t i = 0; i < p.runs.size(); ++i)
        if (static_cast<int>(i % static_cast<std::size_t>(req.shard_n)) == req.shard_k)
            p.scope.push_back(i);
    if (req.shard_n > 1) p.shard = std::to_string(req.shard_k) + "/" + std::to_string(req.shard_n);
    return p;
}

std::string runs_text(const Prepared& p) {
    const Sweep& s = p.sweep;
    std::string t = std::to_string(p.runs.size()) + " runs (";
    if (p.calibrate) {
        const int w = p.calibrate->waves;
        return t + "calibration, " + std::to_string(w) + (w == 1 ? " wave" : " waves") +
               " so far, " + std::to_string(s.calibrate->replicas) +
               " replicas per point and gamma_n)";
    }
    t += std::to_string(p.refine ? p.refine->points.size() : s.points()) + " points x " +
         std::to_string(s.replicas) + " replicas";
    if (p.refine && p.refine->topped_up > 0)
        t += ", " + std::to_string(p.refine->topped_up) + " topped up to " +
             std::to_string(s.refine->replicas);
    return t + ")";
}

ClaimResult claim_run(const ResultsDir& dir, const RunSpec& run, bool retry_failed, double since) {
    ClaimResult c;
    c.lock = dir.claim(run.id);
    if (!c.lock) return c; // busy
    c.record = dir.probe(run.id, false);
    if (c.record.state == RunState::done) {
        c.what = Claimed::done;
        c.lock.reset();
        return c;
    }
    if (c.record.state == RunState::failed && !(retry_failed && dir.failure_time(run.id) < since)) {
        c.what = Claimed::failed;
        c.lock.reset();
        return c;
    }
    dir.remove_partial(run.id);
    dir.write_scene(run);
    c.what = Claimed::run;
    return c;
}

namespace {

double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

std::optional<std::size_t> RunQueue::next() {
    if (!fresh_.empty()) {
        const std::size_t i = fresh_.front();
        fresh_.pop_front();
        return i;
    }
    if (!held_.empty() && held_.front().second <= steady_seconds()) {
        const std::size_t i = held_.front().first;
        held_.pop_front();
        return i;
    }
    return std::nullopt;
}

void RunQueue::retry_later(std::size_t index) {
    held_.emplace_back(index, steady_seconds() + 1.0);
}

void record_outcome(const ResultsDir& dir, const RunSpec& run, const Outcome& o) {
    if (o.state == RunState::failed) dir.write_failure(run.id, o.error, o.wall_seconds);
    if (o.state == RunState::done) dir.clear_failure(run.id);
}

Session::Session(Prepared& p, const RunRequest& req, std::string executor, int workers)
    : p_(p)
    , req_(req)
    , executor_(std::move(executor))
    , workers_(workers)
    , since_(epoch_now())
    , t0_(std::chrono::steady_clock::now()) {}

std::vector<std::size_t> Session::begin() {
    p_.dir.adopt(p_.sweep, p_.where);
    // A sampled design or variants: the design table beside index.csv, for the analysis and
    // `study gsa` (the same text as `study design --csv`).
    if (p_.sweep.sample || !p_.sweep.variants.empty()) {
        Expansion e{p_.runs, p_.design};
        write_file_atomic((fs::path(p_.dir.root()) / layout::kDesignCsv).string(),
                          design_csv(p_.sweep, e));
    }
    if (p_.refine)
        write_file_atomic((fs::path(p_.dir.root()) / kRefineCsv).string(),
                          refine_csv(p_.sweep, *p_.refine));
    const int removed = p_.dir.remove_stale(p_.runs);
    const std::size_t n = p_.runs.size();
    records_.resize(n);
    in_scope_.assign(n, false);
    busy_.assign(n, false);
    lost_.assign(n, "");
    for (const std::size_t i : p_.scope)
        in_scope_[i] = true;
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < n; ++i) {
        records_[i] = p_.dir.probe(p_.runs[i].id);
        if (!in_scope_[i]) continue;
        const RunState s = records_[i].state;
        if (s == RunState::done) {
            ++cached_done_;
        } else if (s == RunState::failed && !req_.retry_failed) {
            ++cached_failed_;
        } else {
            todo.push_back(i);
        }
    }
    write_index(true);
    monitor_ = std::make_unique<Monitor>(!req_.quiet, p_.scope.size(), cached_done_, cached_failed_,
                                         workers_);
    if (!req_.quiet) {
        const Sweep& s = p_.sweep;
        std::printf("%s: %s", s.name.c_str(), runs_text(p_).c_str());
        if (p_.refine)
            std::printf(", refinement round %d (%s)", p_.refine->rounds - 1,
                        p_.refine->state.c_str());
        if (!p_.shard.empty())
            std::printf(", shard %s: %zu runs", p_.shard.c_str(), p_.scope.size());
        std::printf("; %zu already done, %zu failed earlier%s, %zu to run with %d %s -> %s\n",
                    cached_done_, cached_failed_,
                    cached_failed_ > 0 && !req_.retry_failed ? " (kept; --retry-failed reruns)"
                                                             : "",
                    todo.size(), workers_,
                    executor_ == "mpi" ? "MPI workers" : (workers_ == 1 ? "job" : "jobs"),
                    p_.dir.root().c_str());
        if (removed > 0)
            std::printf("removed %d partial run file%s left by interrupted runs\n", removed,
                        removed == 1 ? "" : "s");
        std::fflush(stdout);
    }
    return todo;
}

void Session::started(std::size_t index) {
    records_[index].state = RunState::running;
    busy_[index] = true;
    monitor_->started(p_.runs[index]);
    index_dirty_ = true;
}

void Session::progress(std::size_t index, double fraction) {
    monitor_->progress(index, fraction);
}

void Session::finished(std::size_t index, Claimed how, const Outcome& o) {
    if (how == Claimed::busy) { // started elsewhere: not ours after all
        busy_[index] = false;
        records_[index] = p_.dir.probe(p_.runs[index].id);
        monitor_->cancelled(index);
        return;
    }
    records_[index] = RunRecord{o.state, o.wall_seconds, o.error};
    busy_[index] = false;
    if (how == Claimed::run) {
        if (o.state == RunState::done) ++computed_done_;
        if (o.state == RunState::failed) ++computed_failed_;
    } else if (how == Claimed::done) {
        ++found_done_;
    } else if (how == Claimed::failed) {
        ++found_failed_;
    }
    if (o.state == RunState::pending) {
        records_[index].error.clear();
    } else {
        monitor_->finished(p_.runs[index], o, how == Claimed::run);
    }
    index_dirty_ = true;
    write_index(false);
}

void Session::lost(std::size_t index, const std::string& why) {
    busy_[index] = false;
    lost_[index] = why;
    records_[index] = RunRecord{RunState::pending, NAN, why};
    monitor_->lost(p_.runs[index], why);
    index_dirty_ = true;
    write_index(false);
}

void Session::tick() {
    monitor_->tick();
    write_index(false);
}

void Session::write_index(bool force) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (!force && (!index_dirty_ || t - last_index_ < 2.0)) return;
    // Runs nobody here is running may have been finished by another runner (shards, a second
    // `study run`): their state comes from disk.
    // A lost run stays pending on disk (so that a rerun computes it): keep saying why.
    for (std::size_t i = 0; i < records_.size(); ++i)
        if (!busy_[i] && records_[i].state != RunState::done) {
            records_[i] = p_.dir.probe(p_.runs[i].id);
            if (records_[i].state == RunState::pending && !lost_[i].empty())
                records_[i].error = lost_[i];
        }
    p_.dir.write_index(p_.sweep, p_.runs, records_);
    index_dirty_ = false;
    last_index_ = t;
}

int Session::end(bool interrupted) {
    if (monitor_) monitor_->finish();
    for (std::size_t i = 0; i < busy_.size(); ++i)
        if (busy_[i]) records_[i].state = RunState::pending;
    busy_.assign(busy_.size(), false);
    write_index(true);
    std::size_t done = 0, failed = 0, open = 0;
    std::vector<std::size_t> failures, lost;
    for (const std::size_t i : p_.scope) {
        if (records_[i].state == RunState::done)
            ++done;
        else if (records_[i].state == RunState::failed) {
            ++failed;
            failures.push_back(i);
        } else if (!lost_[i].empty()) {
            lost.push_back(i);
        } else {
            ++open;
        }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::printf("%s: %zu of %zu runs done, %zu failed", p_.sweep.name.c_str(), done,
                p_.scope.size(), failed);
    if (!lost.empty()) std::printf(", %zu lost", lost.size());
    if (open > 0) std::printf(", %zu not run", open);
    std::printf(" (%zu computed now, %zu already done", computed_done_ + computed_failed_,
                cached_done_);
    if (found_done_ + found_failed_ > 0)
        std::printf(", %zu by another runner", found_done_ + found_failed_);
    std::printf(") in %.1f s -> %s\n", wall,
                (fs::path(p_.dir.root()) / layout::kIndexCsv).string().c_str());
    if (!failures.empty()) {
        std::printf("failed runs (reasons also in index.csv and runs/<id>/failure.yaml):\n");
        std::size_t shown = 0;
        for (const std::size_t i : failures) {
            if (++shown > 20) {
                std::printf("  ... and %zu more (study status %s)\n", failures.size() - 20,
                            p_.dir.root().c_str());
                break;
            }
            std::printf("  %s  %s: %s\n", p_.runs[i].id.c_str(), p_.runs[i].label().c_str(),
                        records_[i].error.c_str());
        }
        if (cached_failed_ > 0 && !req_.retry_failed)
            std::printf("%zu of them failed in an earlier invocation; --retry-failed reruns "
                        "them\n",
                        cached_failed_);
    }
    if (!lost.empty()) {
        std::printf(
            "lost runs (their MPI worker rank died; the next `study run` computes them):\n");
        for (const std::size_t i : lost)
            std::printf("  %s  %s: %s\n", p_.runs[i].id.c_str(), p_.runs[i].label().c_str(),
                        lost_[i].c_str());
    }
    if (interrupted) {
        const int sig = InterruptGuard::signal_number();
        std::printf("interrupted by signal %d (%s): runs in flight were abandoned (no partial "
                    "file is kept); rerun the same command to resume\n",
                    sig, strsignal(sig));
    }
    std::fflush(stdout);
    if (interrupted) return interrupted_exit_code();
    return failed > 0 || open > 0 || !lost.empty() ? 1 : 0;
}

Provenance Session::common(int rank) const {
    Provenance c;
    std::error_code ec;
    c.emplace_back("sweep", p_.sweep.name);
    c.emplace_back("sweep_file", fs::absolute(p_.sweep.file, ec).lexically_normal().string());
    c.emplace_back("master_seed", std::to_string(p_.sweep.seed));
    c.emplace_back("executor", executor_);
    c.emplace_back("rank", std::to_string(rank));
    if (!p_.shard.empty()) c.emplace_back("shard", p_.shard);
    return c;
}

} // namespace gs::study
