// The MPI executor's wire protocol (protocol.hpp): polling receives, non-blocking sends and
// heartbeats, and the exits (MPI_Finalize under an alarm, or _exit after a death).
#include "study/exec/mpi/protocol.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

namespace gs::study::mpi {

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void nap() {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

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

void Outbox::send(int to, Tag tag, std::string text) {
    reap();
    Item& it = items_.emplace_back();
    it.text = std::move(text);
    MPI_Isend(it.text.data(), static_cast<int>(it.text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD,
              &it.request);
}

void Outbox::reap() {
    for (auto it = items_.begin(); it != items_.end();) {
        int done = 0;
        MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
        it = done ? items_.erase(it) : std::next(it);
    }
}

bool Outbox::flush(double timeout) {
    const double until = seconds() + timeout;
    for (reap(); !items_.empty() && seconds() < until; reap())
        nap();
    return items_.empty();
}

Pulse::Pulse(double interval, double timeout)
    : interval_(interval)
    , timeout_(timeout)
    , heard_(seconds()) {}

void Pulse::tick() {
    if (request_ != MPI_REQUEST_NULL) {
        int done = 0;
        MPI_Test(&request_, &done, MPI_STATUS_IGNORE);
    }
    if (request_ == MPI_REQUEST_NULL && seconds() - posted_ >= interval_) {
        posted_ = seconds();
        MPI_Issend(&beat_, 0, MPI_CHAR, 0, kBeat, MPI_COMM_WORLD, &request_);
    }
}

void Pulse::heard() {
    heard_ = seconds();
}

bool Pulse::master_dead() const {
    return request_ != MPI_REQUEST_NULL && seconds() - std::max(posted_, heard_) > timeout_;
}

bool Pulse::flush(double timeout) {
    const double until = seconds() + timeout;
    while (request_ != MPI_REQUEST_NULL && seconds() < until) {
        int done = 0;
        MPI_Test(&request_, &done, MPI_STATUS_IGNORE);
        if (!done) nap();
    }
    return request_ == MPI_REQUEST_NULL;
}

namespace {

volatile sig_atomic_t g_exit_code = 0;

void exit_on_alarm(int) {
    ::_exit(g_exit_code);
}

} // namespace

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

} // namespace gs::study::mpi
