// `study export`: a run's frames as text files that OVITO reads natively (docs/run-file.md#export):
// a LAMMPS text dump (`dump custom` layout) or extended XYZ (read by ASE too), grains (type 1,
// species Si) then wall particles (type 2, species Fe), z = 0, container frame, cgs units.
#pragma once

#include <ostream>
#include <string>

#include "analysis/view/run_view.hpp"

namespace gs::analysis {

enum class ExportFormat { lammps_dump, xyz };

/// The extended XYZ columns. Species are element symbols because ASE refuses anything else: Si
/// stands for a grain, Fe for a wall particle (labels only: the masses column holds the real
/// masses, radius the radii). velo is OVITO's Velocity; momenta and masses are ASE's arrays
/// (get_velocities() divides them; wall particles have mass 0 and momentum 0).
inline constexpr char kXyzProperties[] =
    "species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:radius:R:1:omega:R:1:wall:I:1";
inline constexpr char kXyzGrainSpecies[] = "Si";
inline constexpr char kXyzWallSpecies[] = "Fe";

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
