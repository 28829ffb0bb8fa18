// MPI executor (mpi.hpp). Messages are short strings sent with MPI_Isend: a blocking send to a rank
// that died can hang for ever over TCP, so no rank ever waits on a send to a peer that may be dead.
// Start-up: each worker sends kHello (its expansion's digest, or its input error); rank 0 answers
// kGo or kQuit. Then workers send kReady, kStarted, kProgress and kResult for each run they are
// given, a kBeat heartbeat about every second, and kBye after kStop. Rank 0 only dispatches (it
// polls with MPI_Iprobe and sleeps, so it costs no core).
// Liveness (README, "Executors"): rank 0 takes a worker it has heard nothing from for the timeout
// as dead and records its run as lost. The heartbeat is an MPI_Issend, which completes only once
// rank 0 has received it: a worker whose heartbeat has waited for the timeout takes rank 0 as dead
// and stops. After a death no rank calls MPI_Finalize, which may then never return.
#include "study/exec/mpi.hpp"

#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/core/errors.hpp"
#include "study/sweep/hash.hpp"

#if GS_HAVE_MPI
// C API only: the deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <deque>
#include <list>
#include <optional>
#include <thread>
#endif

namespace gs::study {

namespace {

int env_int(const char* a, const char* b, int fallback) {
    for (const char* name : {a, b}) {
        const char* v = std::getenv(name);
        if (v && *v) return std::atoi(v);
    }
    return fallback;
}

} // namespace

int launcher_size() {
    return env_int("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", 1);
}

int launcher_rank() {
    return env_int("OMPI_COMM_WORLD_RANK", "PMI_RANK", 0);
}

bool launcher_is_openmpi() {
    const char* v = std::getenv("OMPI_COMM_WORLD_SIZE");
    return v && *v;
}

bool launcher_recovery() {
    const char* v = std::getenv("OMPI_MCA_orte_enable_recovery");
    if (!v) return false;
    std::string s(v);
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s == "1" || s == "true" || s == "yes" || s == "on" || s == "enabled";
}

#if GS_HAVE_MPI

bool have_mpi() {
    return true;
}

namespace {

enum Tag : int {
    kHello = 1,
    kGo,
    kQuit,
    kReady,
    kBeat,
    kStarted,
    kProgress,
    kResult,
    kRun,
    kStop,
    kBye
};

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void nap() {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

struct Message {
    int from, tag;
    std::string text;
};

/// A waiting message from `from` (MPI_ANY_SOURCE for any), received; nullopt if none.
std::optional<Message> poll_message(int from) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return std::nullopt;
    int count = 0;
    MPI_Get_count(&st, MPI_CHAR, &count);
    Message m{st.MPI_SOURCE, st.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
    MPI_Recv(m.text.data(), count, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return m;
}

/// Sends that never block: each message's buffer lives until its send completes. A send to a rank
/// that died may never complete and is never waited for.
class Outbox {
  public:
    void send(int to, Tag tag, std::string text) {
        reap();
        Item& it = items_.emplace_back();
        it.text = std::move(text);
        MPI_Isend(it.text.data(), static_cast<int>(it.text.size()), MPI_CHAR, to, tag,
                  MPI_COMM_WORLD, &it.request);
    }
    void reap() {
        for (auto it = items_.begin(); it != items_.end();) {
            int done = 0;
            MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
            it = done ? items_.erase(it) : std::next(it);
        }
    }
    /// Waits up to `timeout` s for the sends to complete; false if some did not.
    bool flush(double timeout) {
        const double until = seconds() + timeout;
        for (reap(); !items_.empty() && seconds() < until; reap())
            nap();
        return items_.empty();
    }

  private:
    struct Item {
        std::string text;
        MPI_Request request = MPI_REQUEST_NULL;
    };
    std::list<Item> items_; // a list: the buffers do not move
};

/// A worker's view of rank 0: a heartbeat every `interval` s, sent with MPI_Issend, which
/// completes only once rank 0 has received it. Rank 0 counts as dead when a heartbeat has waited
/// for `timeout` s and nothing else came from it meanwhile.
class Pulse {
  public:
    Pulse(double interval, double timeout)
        : interval_(interval)
        , timeout_(timeout)
        , heard_(seconds()) {}
    void tick() {
        if (request_ != MPI_REQUEST_NULL) {
            int done = 0;
            MPI_Test(&request_, &done, MPI_STATUS_IGNORE);
        }
        if (request_ == MPI_REQUEST_NULL && seconds() - posted_ >= interval_) {
            posted_ = seconds();
            MPI_Issend(&beat_, 0, MPI_CHAR, 0, kBeat, MPI_COMM_WORLD, &request_);
        }
    }
    /// A message from rank 0 arrived.
    void heard() { heard_ = seconds(); }
    bool master_dead() const {
        return request_ != MPI_REQUEST_NULL && seconds() - std::max(posted_, heard_) > timeout_;
    }
    /// Waits up to `timeout` s for the last heartbeat to be received; false if it was not.
    bool flush(double timeout) {
        const double until = seconds() + timeout;
        while (request_ != MPI_REQUEST_NULL && seconds() < until) {
            int done = 0;
            MPI_Test(&request_, &done, MPI_STATUS_IGNORE);
            if (!done) nap();
        }
        return request_ == MPI_REQUEST_NULL;
    }

  private:
    double interval_, timeout_, heard_, posted_ = -1e300;
    char beat_ = 0;
    MPI_Request request_ = MPI_REQUEST_NULL;
};

volatile sig_atomic_t g_exit_code = 0;

void exit_on_alarm(int) {
    ::_exit(g_exit_code);
}

/// MPI_Finalize, then `code`. A rank that dies after the final exchange can make MPI_Finalize wait
/// for ever (OpenMPI 4.1, seen over TCP): an alarm then ends the process with `code`, everything
/// having been written. It allows ten times the timeout, at least 10 minutes, as MPI_Finalize
/// also waits for rank 0 to write index.csv and the summary.
int finish(int code, double timeout) {
    std::fflush(stdout);
    std::fflush(stderr);
    g_exit_code = code;
    struct sigaction sa {};
    sa.sa_handler = exit_on_alarm;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGALRM, &sa, nullptr);
    ::alarm(static_cast<unsigned>(std::ceil(std::max(600.0, 10 * timeout))));
    MPI_Finalize();
    ::alarm(0);
    return code;
}

/// Ends the process without MPI_Finalize (which may never return once a rank has died), after
/// everything has been written: the deliberate exit after a rank's death.
[[noreturn]] void leave(int code) {
    std::fflush(stdout);
    std::fflush(stderr);
    ::_exit(code);
}

std::vector<std::string> split(const std::string& s, std::size_t fields) {
    std::vector<std::string> out;
    std::size_t at = 0;
    while (out.size() + 1 < fields) {
        const std::size_t tab = s.find('\t', at);
        if (tab == std::string::npos) break;
        out.push_back(s.substr(at, tab - at));
        at = tab + 1;
    }
    out.push_back(s.substr(at));
    out.resize(fields);
    return out;
}

/// "index \t claimed \t state \t wall \t error".
std::string result_text(std::size_t index, Claimed how, const Outcome& o) {
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.17g", o.wall_seconds);
    return std::to_string(index) + "\t" + std::to_string(static_cast<int>(how)) + "\t" +
           std::to_string(static_cast<int>(o.state)) + "\t" + wall + "\t" + o.error;
}

std::string seconds_text(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g s", s);
    return buf;
}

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

/// Rank 0: collects the workers' kHello, checks that every rank expanded the same runs, prepares
/// the folder, dispatches and writes the summary. Returns the exit status (or leaves).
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

/// A worker rank: reports its expansion, waits for rank 0's answer, then runs what it is given.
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

} // namespace

int run_mpi(const RunRequest& req) {
    MPI_Init(nullptr, nullptr);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size < 2) return finish(2, req.mpi_timeout);

    // Every rank expands the sweep itself; all must succeed and agree (rank 0 checks).
    std::optional<Prepared> p;
    std::string error;
    try {
        p = prepare(req);
    } catch (const InputError& e) {
        error = e.what();
    }
    unsigned long long digest = 0;
    if (p) {
        std::string ids;
        for (const RunSpec& r : p->runs)
            ids += r.id;
        digest = stable_hash(ids);
    }
    if (rank == 0) return run_master(p, error, digest, req, size);
    return run_worker(p, error, digest, req, rank, size);
}

#else

bool have_mpi() {
    return false;
}

int run_mpi(const RunRequest&) {
    // Only rank 0 reports and exits 2: a non-zero exit of another rank could make mpirun kill
    // rank 0 before it has printed why.
    if (launcher_rank() != 0) return 0;
    std::fprintf(stderr,
                 "study run: started by an MPI launcher with %d ranks, but this build has no "
                 "MPI support (MPI was not found at configure time); run without mpirun "
                 "(--jobs N), split with --shard K/N, or rebuild with MPI\n",
                 launcher_size());
    return 2;
}

#endif

} // namespace gs::study
