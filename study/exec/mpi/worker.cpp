// An MPI worker rank (roles.hpp, run_worker): after the start-up exchange, it takes one run at a
// time from rank 0, claims it in the shared folder, runs it in a child process (a crashing run
// loses only itself), reports progress and the outcome, and beats while it works.
#include "study/exec/mpi/protocol.hpp"
#include "study/exec/mpi/roles.hpp"

#include <poll.h>

#include <algorithm>

#include "study/exec/child.hpp"
#include "study/exec/store.hpp"

namespace gs::study::mpi {

namespace {

struct WorkerEnd {
    bool orphaned = false; // rank 0 stopped answering
    bool leave = false;    // kStop said: a rank died, leave without MPI_Finalize
};

WorkerEnd worker(const Prepared& p, const RunRequest& req, int rank, const Provenance& common,
                 Outbox& out, Pulse& pulse) {
    WorkerEnd end;
    auto receive = [&]() {
        std::optional<Message> m = poll_message(0);
        if (m) pulse.heard();
        return m;
    };
    auto alive = [&]() {
        pulse.tick();
        out.reap();
        if (pulse.master_dead()) end.orphaned = true;
        return !end.orphaned;
    };
    out.send(0, kReady, "");
    bool stop = false;
    while (!stop && alive()) {
        const std::optional<Message> m = receive();
        if (!m) {
            nap();
            continue;
        }
        if (m->tag == kStop) {
            end.leave = m->text == "1";
            break;
        }
        if (m->tag != kRun) continue;
        const std::size_t index = std::stoul(m->text);
        const RunSpec& run = p.runs[index];
        if (InterruptGuard::interrupted()) {
            out.send(0, kResult,
                     result_text(index, Claimed::run, Outcome{RunState::pending, 0, ""}));
            continue;
        }
        ClaimResult c = claim_run(p.dir, run, req.retry_failed, std::stod(split(m->text, 2)[1]));
        if (c.what != Claimed::run) {
            out.send(0, kResult,
                     result_text(index, c.what,
                                 Outcome{c.record.state, c.record.wall_seconds, c.record.error}));
            continue;
        }
        out.send(0, kStarted, std::to_string(index));
        ChildRun child(run, p.dir, common, {InterruptGuard::fd()});
        double last_sent = -1, last_progress = 0;
        while (true) {
            pollfd fds[2] = {{child.fd(), POLLIN, 0}, {InterruptGuard::fd(), POLLIN, 0}};
            ::poll(fds, 2, 100);
            if (!child.pump()) break;
            if (!stop) {
                if (const std::optional<Message> s = receive(); s && s->tag == kStop) {
                    stop = true;
                    end.leave = s->text == "1";
                }
            }
            const bool master_alive = alive();
            if (stop || !master_alive || InterruptGuard::interrupted()) child.kill();
            if (child.fraction() != last_sent && seconds() - last_progress > 0.5) {
                out.send(0, kProgress,
                         std::to_string(index) + "\t" + std::to_string(child.fraction()));
                last_sent = child.fraction();
                last_progress = seconds();
            }
        }
        const Outcome o = child.wait(p.dir);
        if (o.state != RunState::pending) record_outcome(p.dir, run, o);
        c.lock.reset();
        out.send(0, kResult, result_text(index, Claimed::run, o));
    }
    if (!end.orphaned) out.send(0, kBye, std::to_string(rank));
    return end;
}

} // namespace

int run_worker(std::optional<Prepared>& p, const std::string& error, unsigned long long digest,
               const RunRequest& req, int rank, int size) {
    const double timeout = req.mpi_timeout;
    Outbox out;
    out.send(0, kHello, std::string(p ? "0" : "1") + "\t" + std::to_string(digest) + "\t" + error);
    // Rank 0 answers once every worker has reported and the folder is prepared: wait longer.
    for (const double until = seconds() + 10 * timeout;;) {
        const std::optional<Message> m = poll_message(0);
        if (m && m->tag == kQuit) {
            if (!out.flush(timeout) || m->text == "1") leave(2);
            return finish(2, timeout);
        }
        if (m && m->tag == kGo) break;
        if (seconds() > until) {
            std::fprintf(stderr, "study run: rank %d: no answer from rank 0 for %s: stopping\n",
                         rank, seconds_text(10 * timeout).c_str());
            leave(1);
        }
        out.reap();
        nap();
    }
    InterruptGuard guard;
    Session common_only(*p, req, "mpi", size - 1); // provenance only
    Pulse pulse(std::min(1.0, timeout / 4), timeout);
    const WorkerEnd end = worker(*p, req, rank, common_only.common(rank), out, pulse);
    if (end.orphaned) {
        std::fprintf(stderr,
                     "study run: rank %d: rank 0 has not answered for %s (it died?): stopping; "
                     "finished runs are kept and a rerun resumes\n",
                     rank, seconds_text(timeout).c_str());
        leave(1);
    }
    const int code = InterruptGuard::interrupted() ? interrupted_exit_code() : 0;
    if (!out.flush(timeout) || !pulse.flush(timeout) || end.leave) leave(code);
    return finish(code, timeout);
}

} // namespace gs::study::mpi
