// `study export` and `study show` (docs/run-file.md#export, docs/viewing.md): a run's frames as
// OVITO-readable text, and pictures of a run or a study through gnuplot.
#pragma once

namespace gs::analysis {

/// `study export RUN.h5 --format lammps-dump|xyz [-o FILE] [--frame K | --final]`.
int export_command(int argc, char** argv);

/// `study show RUN.h5|DIR [--frame K | --movie | --final] [--colour C] [--field] [-o FILE]`.
int show_command(int argc, char** argv);

} // namespace gs::analysis
