// MPI executor (mpi.hpp). Messages are short strings; rank 0 only dispatches (it polls with
// MPI_Iprobe and sleeps, so it costs no core), workers send kStarted, kProgress and kResult for
// each run they are given, and kBye after kStop.
#include "study/exec/mpi.hpp"

#include <poll.h>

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
#include <optional>
#include <set>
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

#if GS_HAVE_MPI

bool have_mpi() {
    return true;
}

namespace {

enum Tag : int { kReady = 1, kStarted, kProgress, kResult, kRun, kStop, kBye };

void send(int to, Tag tag, const std::string& text) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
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

void nap() {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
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

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void worker(const Prepared& p, const RunRequest& req, int rank, const Provenance& common) {
    send(0, kReady, "");
    bool stop = false;
    while (!stop) {
        std::optional<Message> m;
        while (!(m = poll_message(0)))
            nap();
        if (m->tag == kStop) break;
        if (m->tag != kRun) continue;
        const std::size_t index = std::stoul(m->text);
        const RunSpec& run = p.runs[index];
        if (InterruptGuard::interrupted()) {
            send(0, kResult, result_text(index, Claimed::run, Outcome{RunState::pending, 0, ""}));
            continue;
        }
        ClaimResult c = claim_run(p.dir, run, req.retry_failed, std::stod(split(m->text, 2)[1]));
        if (c.what != Claimed::run) {
            send(0, kResult,
                 result_text(index, c.what,
                             Outcome{c.record.state, c.record.wall_seconds, c.record.error}));
            continue;
        }
        send(0, kStarted, std::to_string(index));
        ChildRun child(run, p.dir, common, {InterruptGuard::fd()});
        double last_sent = -1, last_progress = 0;
        while (true) {
            pollfd fds[2] = {{child.fd(), POLLIN, 0}, {InterruptGuard::fd(), POLLIN, 0}};
            ::poll(fds, 2, 100);
            if (!child.pump()) break;
            if (!stop) {
                if (std::optional<Message> s = poll_message(0); s && s->tag == kStop) stop = true;
            }
            if (stop || InterruptGuard::interrupted()) child.kill();
            if (child.fraction() != last_sent && seconds() - last_progress > 0.5) {
                send(0, kProgress, std::to_string(index) + "\t" + std::to_string(child.fraction()));
                last_sent = child.fraction();
                last_progress = seconds();
            }
        }
        const Outcome o = child.wait(p.dir);
        if (o.state != RunState::pending) record_outcome(p.dir, run, o);
        c.lock.reset();
        send(0, kResult, result_text(index, Claimed::run, o));
    }
    send(0, kBye, std::to_string(rank));
}

void master(Session& session, const std::vector<std::size_t>& todo, int size) {
    RunQueue queue(todo);
    std::deque<int> idle;
    std::set<int> working, retired;
    char since_text[40];
    std::snprintf(since_text, sizeof since_text, "%.6f", session.since());

    auto handle = [&](const Message& m) {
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
            working.erase(m.from);
            if (how == Claimed::busy) {
                queue.retry_later(index);
                session.finished(index, how, o);
            } else {
                session.finished(index, how, o);
                if (how == Claimed::run && o.state == RunState::pending) { // the worker stopped
                    retired.insert(m.from);
                    queue.put_back(index);
                }
            }
            if (!retired.contains(m.from)) idle.push_back(m.from);
        }
    };

    while (true) {
        bool any = false;
        while (std::optional<Message> m = poll_message(MPI_ANY_SOURCE)) {
            handle(*m);
            any = true;
        }
        if (InterruptGuard::interrupted()) break;
        while (!idle.empty()) {
            const std::optional<std::size_t> next = queue.next();
            if (!next) break;
            const std::size_t index = *next;
            const int w = idle.front();
            idle.pop_front();
            working.insert(w);
            send(w, kRun, std::to_string(index) + "\t" + since_text);
        }
        const bool left = !queue.empty();
        if (working.empty() && (!left || static_cast<int>(retired.size()) == size - 1)) break;
        if (!any) nap();
        session.tick();
    }
    for (int w = 1; w < size; ++w)
        send(w, kStop, "");
    int byes = 0;
    while (byes < size - 1) {
        if (std::optional<Message> m = poll_message(MPI_ANY_SOURCE)) {
            if (m->tag == kBye)
                ++byes;
            else
                handle(*m);
        } else {
            nap();
            session.tick();
        }
    }
}

} // namespace

int run_mpi(const RunRequest& req) {
    MPI_Init(nullptr, nullptr);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    auto finish = [](int code) {
        std::fflush(stdout);
        std::fflush(stderr);
        MPI_Finalize();
        return code;
    };

    // Every rank expands the sweep itself; all must succeed and agree.
    std::optional<Prepared> p;
    std::string error;
    try {
        p = prepare(req);
    } catch (const InputError& e) {
        error = e.what();
    }
    int bad = error.empty() ? 0 : 1, any_bad = 0, root_bad = bad;
    MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Bcast(&root_bad, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (any_bad) {
        if (rank == 0 && bad) std::fprintf(stderr, "study run: %s\n", error.c_str());
        if (rank != 0 && bad && !root_bad)
            std::fprintf(stderr, "study run: rank %d: %s\n", rank, error.c_str());
        return finish(2);
    }
    std::string ids;
    for (const RunSpec& r : p->runs)
        ids += r.id;
    const unsigned long long digest = stable_hash(ids);
    unsigned long long lo = 0, hi = 0;
    MPI_Allreduce(&digest, &lo, 1, MPI_UNSIGNED_LONG_LONG, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(&digest, &hi, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
    if (lo != hi) {
        if (rank == 0)
            std::fprintf(stderr,
                         "study run: the MPI ranks expand %s into different runs "
                         "(different scene files or builds on the nodes?)\n",
                         req.input.c_str());
        return finish(2);
    }
    if (size < 2) return finish(2);

    InterruptGuard guard;
    int ok = 1;
    std::optional<Session> session;
    std::vector<std::size_t> todo;
    if (rank == 0) {
        session.emplace(*p, req, "mpi", size - 1);
        try {
            todo = session->begin();
        } catch (const InputError& e) {
            std::fprintf(stderr, "study run: %s\n", e.what());
            ok = 0;
        }
    }
    MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (!ok) return finish(2);
    if (rank != 0) {
        Session common_only(*p, req, "mpi", size - 1); // provenance only
        worker(*p, req, rank, common_only.common(rank));
        return finish(InterruptGuard::interrupted() ? interrupted_exit_code() : 0);
    }
    master(*session, todo, size);
    return finish(session->end(InterruptGuard::interrupted()));
}

#else

bool have_mpi() {
    return false;
}

int run_mpi(const RunRequest&) {
    if (launcher_rank() == 0)
        std::fprintf(stderr,
                     "study run: started by an MPI launcher with %d ranks, but this build has no "
                     "MPI support (MPI was not found at configure time); run without mpirun "
                     "(--jobs N), split with --shard K/N, or rebuild with MPI\n",
                     launcher_size());
    return 2;
}

#endif

} // namespace gs::study
