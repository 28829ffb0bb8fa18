// Forked runs and signal handling (child.hpp).
#include "study/exec/child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "engine/core/errors.hpp"
#include "engine/run/simulation.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace {

/// Pipe record: kind 1 progress (a = cycle, b = cycles), kind 2 error text of `len` bytes.
struct Record {
    std::int32_t kind, a, b;
    std::uint32_t len;
};

void write_all(int fd, const void* data, std::size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return;
        }
        p += w;
        n -= static_cast<std::size_t>(w);
    }
}

[[noreturn]] void child_main(const RunSpec& run, const ResultsDir& dir, const Provenance& common,
                             int wfd) {
    const std::string log = (fs::path(dir.run_dir(run.id)) / "run.log").string();
    const int lfd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (lfd >= 0) {
        ::dup2(lfd, STDOUT_FILENO);
        ::dup2(lfd, STDERR_FILENO);
        ::close(lfd);
    }
    auto send_error = [&](const std::string& msg) {
        const int flags = ::fcntl(wfd, F_GETFL);
        ::fcntl(wfd, F_SETFL, flags & ~O_NONBLOCK);
        const Record r{2, 0, 0, static_cast<std::uint32_t>(msg.size())};
        write_all(wfd, &r, sizeof r);
        write_all(wfd, msg.data(), msg.size());
        std::fprintf(stderr, "%s\n", msg.c_str());
        std::fflush(stderr);
    };
    int code = 3;
    try {
        engine::RunOptions ro;
        ro.out_file = dir.run_file(run.id);
        ro.provenance = run_provenance(run, common);
        ro.progress = [wfd](const engine::RunProgress& p) {
            // Non-blocking: a slow parent drops progress, never stalls the run.
            const Record r{1, static_cast<std::int32_t>(p.cycle),
                           static_cast<std::int32_t>(p.cycles), 0};
            [[maybe_unused]] const ssize_t w = ::write(wfd, &r, sizeof r);
        };
        const engine::RunSummary s = engine::run_scene(run.scene, ro);
        if (s.resumed_at >= 0)
            std::printf("run %s resumed from its checkpoint after cycle %ld\n", run.id.c_str(),
                        s.resumed_at);
        std::printf("run %s complete: %ld steps in %.2f s\n", run.id.c_str(), s.steps,
                    s.wall_seconds);
        code = 0;
    } catch (const RunError& e) {
        send_error(e.what());
        code = 1;
    } catch (const InputError& e) {
        send_error(std::string("bad input: ") + e.what());
        code = 2;
    } catch (const std::exception& e) {
        send_error(std::string("error: ") + e.what());
        code = 3;
    } catch (...) {
        send_error("error: unknown exception");
        code = 3;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    ::_exit(code);
}

std::string signal_text(int sig) {
    const char* d = ::strsignal(sig);
    return "killed by signal " + std::to_string(sig) + " (" + (d ? d : "?") + ")";
}

volatile sig_atomic_t g_signal = 0;
int g_pipe[2] = {-1, -1};
struct sigaction g_old[3];
constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};

void on_signal(int sig) {
    if (g_signal == 0) g_signal = sig;
    const int saved = errno;
    const char c = 1;
    [[maybe_unused]] const ssize_t w = ::write(g_pipe[1], &c, 1);
    errno = saved;
}

} // namespace

Provenance run_provenance(const RunSpec& run, const Provenance& common) {
    Provenance p = common;
    p.emplace_back("run_id", run.id);
    p.emplace_back("replica", std::to_string(run.replica));
    std::string params = "{";
    for (const auto& [k, v] : run.params)
        params += (params.size() > 1 ? ", " : "") + k + ": " + RunSpec::display(v);
    p.emplace_back("parameters", params + "}");
    return p;
}

ChildRun::ChildRun(const RunSpec& run, const ResultsDir& dir, const Provenance& common,
                   const std::vector<int>& close_fds)
    : run_(&run)
    , start_(std::chrono::steady_clock::now()) {
    int p[2];
    if (::pipe2(p, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ < 0) {
        const int err = errno;
        ::close(p[0]);
        ::close(p[1]);
        throw std::runtime_error(std::string("cannot fork a run process: ") + std::strerror(err));
    }
    if (pid_ == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL); // a killed runner takes its runs with it
        if (::getppid() != parent) ::_exit(4);
        ::setpgid(0, 0); // Ctrl-C reaches the runner, which stops its children itself
        for (const int s : kSignals)
            ::signal(s, SIG_DFL);
        ::signal(SIGPIPE, SIG_DFL);
        ::close(p[0]);
        for (const int fd : close_fds)
            if (fd >= 0) ::close(fd);
        ::fcntl(p[1], F_SETFL, ::fcntl(p[1], F_GETFL) | O_NONBLOCK);
        child_main(run, dir, common, p[1]);
    }
    ::close(p[1]);
    fd_ = p[0];
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

ChildRun::ChildRun(ChildRun&& o) noexcept
    : run_(o.run_)
    , pid_(o.pid_)
    , fd_(o.fd_)
    , killed_(o.killed_)
    , buf_(std::move(o.buf_))
    , error_(std::move(o.error_))
    , fraction_(o.fraction_)
    , start_(o.start_) {
    o.pid_ = -1;
    o.fd_ = -1;
}

ChildRun::~ChildRun() {
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0) { // not waited for: never leave a zombie or a runaway run
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
}

double ChildRun::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool ChildRun::pump() {
    char tmp[4096];
    bool open = true;
    while (true) {
        const ssize_t n = ::read(fd_, tmp, sizeof tmp);
        if (n > 0) {
            buf_.append(tmp, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        open = n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK); // 0: the child closed its end
        break;
    }
    std::size_t at = 0;
    while (buf_.size() - at >= sizeof(Record)) {
        Record r;
        std::memcpy(&r, buf_.data() + at, sizeof r);
        if (buf_.size() - at - sizeof r < r.len) break;
        if (r.kind == 1 && r.b > 0) fraction_ = static_cast<double>(r.a) / r.b;
        if (r.kind == 2) error_.assign(buf_.data() + at + sizeof r, r.len);
        at += sizeof r + r.len;
    }
    buf_.erase(0, at);
    return open;
}

void ChildRun::kill() {
    if (pid_ > 0) ::kill(pid_, SIGKILL);
    killed_ = true;
}

Outcome ChildRun::wait(const ResultsDir& dir) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    while (pump()) { // anything sent just before the end
    }
    Outcome o;
    o.wall_seconds = elapsed();
    dir.remove_partial(run_->id); // a killed run's partial files
    const RunRecord rec = dir.probe(run_->id);
    if (rec.state == RunState::done) { // rename happened: a complete result, however it ended
        o.state = RunState::done;
        if (std::isfinite(rec.wall_seconds)) o.wall_seconds = rec.wall_seconds;
        return o;
    }
    if (killed_) {
        o.state = RunState::pending;
        o.error = "interrupted";
        return o;
    }
    o.state = RunState::failed;
    if (WIFSIGNALED(status)) {
        o.error = signal_text(WTERMSIG(status));
        if (!error_.empty()) o.error += ": " + error_;
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        o.error = "the run process exited without a complete run file";
    } else {
        o.error = error_.empty()
                      ? "the run process exited with status " + std::to_string(WEXITSTATUS(status))
                      : error_;
    }
    return o;
}

InterruptGuard::InterruptGuard() {
    g_signal = 0;
    if (g_pipe[0] < 0) {
        if (::pipe2(g_pipe, O_CLOEXEC | O_NONBLOCK) != 0)
            throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
    }
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; ++i)
        ::sigaction(kSignals[i], &sa, &g_old[i]);
}

InterruptGuard::~InterruptGuard() {
    for (int i = 0; i < 3; ++i)
        ::sigaction(kSignals[i], &g_old[i], nullptr);
}

bool InterruptGuard::interrupted() {
    return g_signal != 0;
}

int InterruptGuard::signal_number() {
    return g_signal;
}

int InterruptGuard::fd() {
    return g_pipe[0];
}

int interrupted_exit_code() {
    return 128 + (g_signal != 0 ? static_cast<int>(g_signal) : SIGINT);
}

} // namespace gs::study
