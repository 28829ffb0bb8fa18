// MPI rank 0 (roles.hpp, run_master): the start-up check that every worker expanded the same runs,
// then dispatch, one run at a time to idle workers; a worker silent for --mpi-timeout s is dead.
// Rank 0 polls with MPI_Iprobe and sleeps, so it costs no core. After a death no rank calls
// MPI_Finalize, which may then never return.
#include "study/exec/mpi/protocol.hpp"
#include "study/exec/mpi/roles.hpp"

#include <cstdio>
#include <deque>

#include "engine/core/errors.hpp"
#include "study/exec/launcher.hpp"

namespace gs::study::mpi {

namespace {

/// Rank 0's record of a worker rank.
struct Peer {
    bool joined = false;  // its kHello was good and it got kGo
    bool dead = false;    // silent for the timeout (or never reported)
    bool retired = false; // stopped taking runs (interrupted)
    bool bye = false;
    double heard = 0;               // when rank 0 last heard from it
    std::optional<std::size_t> run; // handed out, no kResult yet
};

/// Hands out the runs to the joined workers and stops them; true if a rank died (then no rank may
/// call MPI_Finalize).
bool master(Session& session, const std::vector<std::size_t>& todo, std::vector<Peer>& peers,
            Outbox& out, double timeout, bool died) {
    RunQueue queue(todo);
    std::deque<int> idle;
    char since_text[40];
    std::snprintf(since_text, sizeof since_text, "%.6f", session.since());
    const int size = static_cast<int>(peers.size());

    auto handle = [&](const Message& m) {
        Peer& w = peers[m.from];
        if (w.dead) { // taken as dead, yet alive: whatever its run did shows on disk
            if (m.tag == kHello) out.send(m.from, kQuit, "1");
            return;
        }
        w.heard = seconds();
        if (m.tag == kReady) {
            idle.push_back(m.from);
        } else if (m.tag == kStarted) {
            session.started(std::stoul(m.text));
        } else if (m.tag == kProgress) {
            const auto f = split(m.text, 2);
            session.progress(std::stoul(f[0]), std::stod(f[1]));
        } else if (m.tag == kResult) {
            const auto f = split(m.text, 5);
            const std::size_t index = std::stoul(f[0]);
            const auto how = static_cast<Claimed>(std::stoi(f[1]));
            const Outcome o{static_cast<RunState>(std::stoi(f[2])), std::stod(f[3]), f[4]};
            w.run.reset();
            if (how == Claimed::busy) queue.retry_later(index);
            session.finished(index, how, o);
            if (how == Claimed::run && o.state == RunState::pending) { // the worker stopped
                w.retired = true;
                queue.put_back(index);
            }
            if (!w.retired) idle.push_back(m.from);
        } else if (m.tag == kBye) {
            w.bye = true;
        }
    };

    // A worker silent for the timeout is dead: its run is lost, no more runs go to it.
    auto check = [&]() {
        const double t = seconds();
        for (int r = 1; r < size; ++r) {
            Peer& w = peers[r];
            if (!w.joined || w.dead || w.bye || t - w.heard <= timeout) continue;
            w.dead = true;
            died = true;
            std::erase(idle, r);
            const std::string why = "worker rank " + std::to_string(r) +
                                    " died (no heartbeat for " + seconds_text(timeout) + ")";
            if (w.run)
                session.lost(*w.run, why);
            else
                std::fprintf(stderr, "study run: %s while idle; going on without it\n",
                             why.c_str());
            w.run.reset();
        }
    };

    auto serve = [&]() {
        bool any = false;
        while (const std::optional<Message> m = poll_message(MPI_ANY_SOURCE)) {
            handle(*m);
            any = true;
        }
        check();
        out.reap();
        return any;
    };

    while (true) {
        const bool any = serve();
        if (InterruptGuard::interrupted()) break;
        while (!idle.empty()) {
            const std::optional<std::size_t> next = queue.next();
            if (!next) break;
            const int w = idle.front();
            idle.pop_front();
            peers[w].run = *next;
            out.send(w, kRun, std::to_string(*next) + "\t" + since_text);
        }
        bool busy = false, able = false;
        for (int r = 1; r < size; ++r) {
            const Peer& w = peers[r];
            busy = busy || (!w.dead && w.run);
            able = able || (w.joined && !w.dead && !w.retired);
        }
        if (!busy && (queue.empty() || !able)) break;
        if (!any) nap();
        session.tick();
    }

    // Stop the live workers; one that dies now is taken as dead like any other.
    const std::string how = died ? "1" : "0";
    for (int r = 1; r < size; ++r)
        if (peers[r].joined && !peers[r].dead) out.send(r, kStop, how);
    while (true) {
        bool waiting = false;
        for (int r = 1; r < size; ++r)
            waiting = waiting || (peers[r].joined && !peers[r].dead && !peers[r].bye);
        if (!waiting) break;
        if (!serve()) {
            nap();
            session.tick();
        }
    }
    for (const Peer& w : peers)
        died = died || w.dead;
    return died;
}

} // namespace

int run_master(std::optional<Prepared>& p, const std::string& error, unsigned long long digest,
               const RunRequest& req, int size) {
    const double timeout = req.mpi_timeout;
    Outbox out;
    std::vector<Peer> peers(static_cast<std::size_t>(size));
    std::string fatal = error;
    std::string worker_error;
    bool mismatch = false;
    int reported = 0;
    for (const double until = seconds() + timeout; reported < size - 1 && seconds() < until;) {
        const std::optional<Message> m = poll_message(MPI_ANY_SOURCE);
        if (!m) {
            nap();
            continue;
        }
        if (m->tag != kHello || peers[m->from].joined) continue;
        Peer& w = peers[m->from];
        w.joined = true;
        w.heard = seconds();
        ++reported;
        const auto f = split(m->text, 3);
        if (f[0] != "0" && worker_error.empty())
            worker_error = "rank " + std::to_string(m->from) + ": " + f[2];
        if (f[0] == "0" && p && std::stoull(f[1]) != digest) mismatch = true;
    }
    bool died = false;
    for (int r = 1; r < size; ++r)
        if (!peers[r].joined) {
            peers[r].dead = died = true;
            std::fprintf(stderr,
                         "study run: rank %d did not report within %s; going on without it\n", r,
                         seconds_text(timeout).c_str());
        }
    if (fatal.empty()) fatal = worker_error;
    if (fatal.empty() && mismatch)
        fatal = "the MPI ranks expand " + req.input +
                " into different runs (different scene files or builds on the nodes?)";
    if (fatal.empty() && reported == 0) fatal = "no MPI worker rank reported";

    InterruptGuard guard;
    std::optional<Session> session;
    std::vector<std::size_t> todo;
    if (fatal.empty()) {
        if (launcher_is_openmpi() && !launcher_recovery())
            std::fprintf(stderr,
                         "study run: note: mpirun was started without --enable-recovery, so "
                         "OpenMPI ends the whole job if a rank dies (finished runs are kept and a "
                         "rerun resumes); with `mpirun --enable-recovery` only a dead rank's run "
                         "is lost\n");
        session.emplace(*p, req, "mpi", reported);
        try {
            todo = session->begin();
        } catch (const InputError& e) {
            fatal = e.what();
        }
    }
    const std::string quick = died ? "1" : "0";
    if (!fatal.empty()) {
        std::fprintf(stderr, "study run: %s\n", fatal.c_str());
        for (int r = 1; r < size; ++r)
            if (peers[r].joined) out.send(r, kQuit, quick);
        if (!out.flush(timeout) || died) leave(2);
        return finish(2, timeout);
    }
    const double t = seconds();
    for (int r = 1; r < size; ++r)
        if (peers[r].joined) {
            peers[r].heard = t; // the time spent preparing the folder is not silence
            out.send(r, kGo, "");
        }
    died = master(*session, todo, peers, out, timeout, died);
    const int code = session->end(InterruptGuard::interrupted());
    if (code != 0 && launcher_recovery())
        std::fprintf(stderr,
                     "study run: exit status %d; note that `mpirun --enable-recovery` itself "
                     "exits 0 whatever the ranks return (OpenMPI 4.1): `study status --check %s` "
                     "exits 1 unless every run is done\n",
                     code, p->dir.root().c_str());
    if (!out.flush(timeout) || died) leave(code);
    return finish(code, timeout);
}

} // namespace gs::study::mpi
