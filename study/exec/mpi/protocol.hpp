// The MPI executor's wire protocol (study/exec/mpi.cpp): message tags, non-blocking sends, the
// worker's heartbeat, the encoding of results and the two ways a rank ends. Messages are short
// strings sent with MPI_Isend: a blocking send to a rank that died can hang for ever over TCP, so
// no rank ever waits on a send to a peer that may be dead. Built only with MPI.
#pragma once

// C API only: the deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstddef>
#include <list>
#include <optional>
#include <string>
#include <vector>

#include "study/exec/child.hpp"
#include "study/exec/session.hpp"

namespace gs::study::mpi {

/// Start-up: each worker sends kHello (its expansion's digest, or its input error); rank 0 answers
/// kGo or kQuit. Then workers send kReady, kStarted, kProgress and kResult for each run they are
/// given (kRun), a kBeat heartbeat about every second, and kBye after kStop.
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

/// Steady-clock seconds.
double seconds();

/// A short sleep between polls (10 ms), so a waiting rank costs no core.
void nap();

struct Message {
    int from, tag;
    std::string text;
};

/// A waiting message from `from` (MPI_ANY_SOURCE for any), received; nullopt if none.
std::optional<Message> poll_message(int from);

/// Sends that never block: each message's buffer lives until its send completes. A send to a rank
/// that died may never complete and is never waited for.
class Outbox {
  public:
    void send(int to, Tag tag, std::string text);
    void reap();
    /// Waits up to `timeout` s for the sends to complete; false if some did not.
    bool flush(double timeout);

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
    Pulse(double interval, double timeout);
    void tick();
    /// A message from rank 0 arrived.
    void heard();
    bool master_dead() const;
    /// Waits up to `timeout` s for the last heartbeat to be received; false if it was not.
    bool flush(double timeout);

  private:
    double interval_, timeout_, heard_, posted_ = -1e300;
    char beat_ = 0;
    MPI_Request request_ = MPI_REQUEST_NULL;
};

/// MPI_Finalize, then `code`. A rank that dies after the final exchange can make MPI_Finalize wait
/// for ever (OpenMPI 4.1, seen over TCP): an alarm then ends the process with `code`, everything
/// having been written. It allows ten times the timeout, at least 10 minutes, as MPI_Finalize
/// also waits for rank 0 to write index.csv and the summary.
int finish(int code, double timeout);

/// Ends the process without MPI_Finalize (which may never return once a rank has died), after
/// everything has been written: the deliberate exit after a rank's death.
[[noreturn]] void leave(int code);

/// The first `fields` tab-separated fields of `s` (the last keeps any further tabs), padded with
/// empty fields.
std::vector<std::string> split(const std::string& s, std::size_t fields);

/// "index \t claimed \t state \t wall \t error".
std::string result_text(std::size_t index, Claimed how, const Outcome& o);

/// "<s> s" in %g.
std::string seconds_text(double s);

} // namespace gs::study::mpi
