// Local process pool (local.hpp).
#include "study/exec/local.hpp"

#include <poll.h>

#include <chrono>
#include <deque>
#include <list>

namespace gs::study {

namespace {

struct Active {
    std::size_t index;
    FileLock lock;
    ChildRun child;
};

} // namespace

bool run_local(Session& session, const std::vector<std::size_t>& todo, int jobs) {
    const Prepared& p = session.prepared();
    const Provenance common = session.common(0);
    InterruptGuard guard;
    RunQueue queue(todo);
    std::list<Active> active;

    // Takes the next run that can be started now and starts it; false if there is none.
    auto launch_one = [&]() -> bool {
        while (true) {
            const std::optional<std::size_t> next = queue.next();
            if (!next) return false;
            const std::size_t index = *next;
            const RunSpec& run = p.runs[index];
            ClaimResult c = claim_run(p.dir, run, session.retry_failed(), session.since());
            if (c.what == Claimed::busy) {
                queue.retry_later(index);
                continue;
            }
            if (c.what != Claimed::run) {
                session.finished(index, c.what,
                                 Outcome{c.record.state, c.record.wall_seconds, c.record.error});
                continue;
            }
            std::vector<int> close_fds = {InterruptGuard::fd()};
            for (const Active& a : active) {
                close_fds.push_back(a.child.fd());
                close_fds.push_back(a.lock.fd());
            }
            active.push_back(
                Active{index, std::move(*c.lock), ChildRun(run, p.dir, common, close_fds)});
            session.started(index);
            return true;
        }
    };

    auto reap = [&](std::list<Active>::iterator it) {
        const Outcome o = it->child.wait(p.dir);
        if (o.state != RunState::pending) record_outcome(p.dir, p.runs[it->index], o);
        const std::size_t index = it->index;
        active.erase(it); // releases the claim after the outcome is on disk
        session.finished(index, Claimed::run, o);
    };

    while (!InterruptGuard::interrupted()) {
        while (static_cast<int>(active.size()) < jobs && launch_one()) {
        }
        if (active.empty() && queue.empty()) break;
        std::vector<pollfd> fds;
        fds.push_back({InterruptGuard::fd(), POLLIN, 0});
        for (const Active& a : active)
            fds.push_back({a.child.fd(), POLLIN, 0});
        ::poll(fds.data(), fds.size(), 200);
        for (auto it = active.begin(); it != active.end();) {
            const auto next = std::next(it);
            if (!it->child.pump()) {
                reap(it);
            } else {
                session.progress(it->index, it->child.fraction());
            }
            it = next;
        }
        session.tick();
    }
    if (!InterruptGuard::interrupted()) return true;
    for (Active& a : active)
        a.child.kill();
    while (!active.empty())
        reap(active.begin());
    return false;
}

} // namespace gs::study
