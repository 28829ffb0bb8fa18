// Local executor: a pool of forked run processes on this machine (--jobs N at a time), taking the
// runs in expansion order; a run held by another runner is retried later (docs/studies.md,
// "Executors"). SIGINT/SIGTERM/SIGHUP kill the runs in flight and stop.
#pragma once

#include <cstddef>
#include <vector>

#include "study/exec/session.hpp"

namespace gs::study {

/// Runs `todo` (indices into the session's runs) with up to `jobs` processes; false if
/// interrupted by a signal.
bool run_local(Session& session, const std::vector<std::size_t>& todo, int jobs);

} // namespace gs::study
