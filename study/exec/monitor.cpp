// Study progress display (monitor.hpp).
#include "study/exec/monitor.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gs::study {

std::string format_clock(double s) {
    if (!std::isfinite(s) || s < 0) return "--:--";
    char buf[32];
    const long t = std::lround(s);
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
    return buf;
}

Monitor::Monitor(bool enabled, std::size_t total, std::size_t done, std::size_t failed, int workers)
    : enabled_(enabled)
    , tty_(isatty(STDERR_FILENO) == 1)
    , total_(total)
    , done_(done)
    , failed_(failed)
    , workers_(std::max(workers, 1))
    , t0_(std::chrono::steady_clock::now()) {}

double Monitor::now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void Monitor::started(const RunSpec& run) {
    running_[run.index] = {now(), 0};
    if (enabled_) draw();
}

void Monitor::progress(std::size_t index, double fraction) {
    const auto it = running_.find(index);
    if (it != running_.end()) it->second.fraction = fraction;
}

void Monitor::finished(const RunSpec& run, const Outcome& o, bool computed) {
    running_.erase(run.index);
    if (o.state == RunState::done) ++done_;
    if (o.state == RunState::failed) ++failed_;
    if (computed && o.state != RunState::pending) {
        ++computed_;
        computed_wall_ += o.wall_seconds;
    }
    if (!enabled_) return;
    if (o.state == RunState::pending) return; // interrupted: the summary says so
    if (tty_ && drawn_) std::fputs("\r\033[K", stderr);
    drawn_ = false;
    const std::string how = !computed ? " (by another runner)" : "";
    if (o.state == RunState::done) {
        if (!tty_)
            std::fprintf(stderr, "[%zu/%zu] done    %s  %s  %.1f s%s\n", done_ + failed_ + lost_,
                         total_, run.id.c_str(), run.label().c_str(), o.wall_seconds, how.c_str());
    } else {
        std::fprintf(stderr, "[%zu/%zu] FAILED  %s  %s%s: %s\n", done_ + failed_ + lost_, total_,
                     run.id.c_str(), run.label().c_str(), how.c_str(), o.error.c_str());
    }
    draw();
}

void Monitor::lost(const RunSpec& run, const std::string& why) {
    running_.erase(run.index);
    ++lost_;
    if (!enabled_) return;
    if (tty_ && drawn_) std::fputs("\r\033[K", stderr);
    drawn_ = false;
    std::fprintf(stderr, "[%zu/%zu] LOST    %s  %s: %s\n", done_ + failed_ + lost_, total_,
                 run.id.c_str(), run.label().c_str(), why.c_str());
    draw();
}

double Monitor::eta() const {
    const double t = now();
    double per_run = computed_ > 0 ? computed_wall_ / static_cast<double>(computed_) : NAN;
    if (!std::isfinite(per_run)) { // nothing finished yet: extrapolate the running runs
        double sum = 0;
        int n = 0;
        for (const auto& [i, r] : running_)
            if (r.fraction > 0.05) {
                sum += (t - r.start) / r.fraction;
                ++n;
            }
        if (n == 0) return NAN;
        per_run = sum / n;
    }
    const std::size_t finished = done_ + failed_ + lost_;
    const std::size_t waiting = total_ - std::min(total_, finished + running_.size());
    double work = static_cast<double>(waiting) * per_run;
    for (const auto& [i, r] : running_)
        work += std::max(0.0, per_run * (1 - r.fraction));
    return work / workers_;
}

void Monitor::draw() {
    const double t = now();
    if (tty_) {
        const std::size_t ended = done_ + failed_ + lost_;
        const double frac = total_ > 0 ? static_cast<double>(ended) / total_ : 1.0;
        const int width = 24, fill = static_cast<int>(std::lround(frac * width));
        std::string bar(static_cast<std::size_t>(fill), '#');
        bar.resize(width, '.');
        std::string runs;
        int shown = 0;
        for (const auto& [i, r] : running_) {
            if (++shown > 8) {
                runs += " ...";
                break;
            }
            char b[16];
            std::snprintf(b, sizeof b, " %.0f%%", 100 * r.fraction);
            runs += b;
        }
        std::fprintf(stderr, "\r\033[K[%s] %zu/%zu  done %zu  failed %zu  running %zu%s%s  ETA %s",
                     bar.c_str(), ended, total_, done_, failed_, running_.size(),
                     runs.empty() ? "" : " (", runs.empty() ? "" : (runs.substr(1) + ")").c_str(),
                     format_clock(eta()).c_str());
        std::fflush(stderr);
        drawn_ = true;
    } else if (t - last_line_ >= 60) {
        std::fprintf(stderr, "[%zu/%zu] %zu done, %zu failed, %zu running, elapsed %s, ETA %s\n",
                     done_ + failed_ + lost_, total_, done_, failed_, running_.size(),
                     format_clock(t).c_str(), format_clock(eta()).c_str());
        last_line_ = t;
    }
    last_draw_ = t;
}

void Monitor::tick() {
    if (!enabled_) return;
    if (tty_ ? now() - last_draw_ >= 0.2 : now() - last_line_ >= 60) draw();
}

void Monitor::finish() {
    if (enabled_ && drawn_) std::fputs("\r\033[K", stderr);
    drawn_ = false;
}

} // namespace gs::study
