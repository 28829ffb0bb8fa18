// Run-file writer: the header every run file carries (/h5md, /parameters, /provenance) and the
// data of one shaken run (/fields/displacement, /observables, /particles), at the paths of
// layout.hpp (docs/run-file.md).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/io/h5file.hpp"
#include "engine/scene/scene.hpp"

namespace gs::engine {

class DisplacementField;
struct EnergySeries;
struct Frames;
struct SettleInfo;
struct System;

/// Extra provenance (sweep name and file, replica, run id, ...), written as attributes.
using Provenance = std::vector<std::pair<std::string, std::string>>;

/// What every run file records besides its data.
struct RunHeader {
    std::string start; // UTC start time
    double wall = 0;   // s
    long steps = 0;
    std::string status; // "complete" or "failed"
    std::string error;
    double dt = 0; // s, as resolved
    std::string integrator, law;
};

/// Writes /h5md, /parameters (the canonical scene and its main numbers) and /provenance.
void write_run_header(io::RunFileWriter& w, const Scene& s, const Provenance& extra,
                      const RunHeader& h);

/// Everything a shaken run's file holds, as the run left it.
struct RunRecord {
    const Scene& scene;
    const Provenance& provenance;
    RunHeader header;
    const System& sys; // final state, neighbour-list counters, ledger e0
    const DisplacementField& field;
    const EnergySeries& ledger; // written if scene.output.ledger
    const Frames& frames;
    const SettleInfo& settle;
};

/// Writes the header and all data of r (w stays open: the caller adds attributes and commits).
void write_run_file(io::RunFileWriter& w, const RunRecord& r);

/// Path of the file a failed run leaves: "<dir>/run.failed.h5" for "<dir>/run.h5".
std::string failed_path(const std::string& out_file);

} // namespace gs::engine
