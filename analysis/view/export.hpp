// `study export`: a run's frames as text files that OVITO reads natively (docs/run-file.md#export):
// a LAMMPS text dump (`dump custom` layout) or extended XYZ, grains (type 1, species G) then wall
// particles (type 2, species W), z = 0, container frame, cgs units.
#pragma once

#include <ostream>
#include <string>

#include "analysis/view/run_view.hpp"

namespace gs::analysis {

enum class ExportFormat { lammps_dump, xyz };

/// "lammps-dump" or "xyz"; throws gs::InputError listing the accepted names otherwise.
ExportFormat export_format_of(const std::string& name);

/// The box (x, y bounds) used by both formats: the container width and the extent of every
/// particle of every frame, discs included; z in [-r_max, r_max].
struct ExportBox {
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0;
};
ExportBox export_box(const RunView& v);

/// Writes every frame of v to out.
void write_export(std::ostream& out, const RunView& v, ExportFormat f);

} // namespace gs::analysis
