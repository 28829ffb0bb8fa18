// LAMMPS text dump and extended XYZ writers (see export.hpp).
#include "analysis/view/export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/core/errors.hpp"
#include "engine/text/number.hpp"

namespace gs::analysis {

namespace {

struct Particle {
    double x, y, vx, vy, r, m, w;
};

/// Every particle of frame k in file order: grains, then the wall particles (at rest in the
/// container frame, no mass of their own: they move with the box).
template <class F>
void each_particle(const RunView& v, const ViewFrame& f, F&& fn) {
    for (std::size_t i = 0; i < v.grains; ++i)
        fn(i, false,
           Particle{f.xy[2 * i], f.xy[2 * i + 1], f.v[2 * i], f.v[2 * i + 1], v.radius[i],
                    v.mass[i], f.omega.empty() ? 0.0 : f.omega[i]});
    for (std::size_t j = 0; j < v.wx.size(); ++j)
        fn(v.grains + j, true, Particle{v.wx[j], v.wy[j], 0, 0, v.wr[j], 0, 0});
}

} // namespace

ExportFormat export_format_of(const std::string& name) {
    if (name == "lammps-dump") return ExportFormat::lammps_dump;
    if (name == "xyz") return ExportFormat::xyz;
    throw InputError("--format: expected lammps-dump or xyz, got '" + name + "'");
}

ExportBox export_box(const RunView& v) {
    double xlo = 0, xhi = v.width, ylo = 0, yhi = 0, rmax = 0;
    for (const ViewFrame& f : v.frames)
        each_particle(v, f, [&](std::size_t, bool, const Particle& p) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.r)) return;
            xlo = std::min(xlo, p.x - p.r);
            xhi = std::max(xhi, p.x + p.r);
            ylo = std::min(ylo, p.y - p.r);
            yhi = std::max(yhi, p.y + p.r);
            rmax = std::max(rmax, p.r);
        });
    if (!(yhi > ylo)) yhi = ylo + 1;
    if (!(xhi > xlo)) xhi = xlo + 1;
    if (!(rmax > 0)) rmax = 1;
    return {xlo, xhi, ylo, yhi, -rmax, rmax};
}

void write_export(std::ostream& out, const RunView& v, ExportFormat fmt) {
    const ExportBox b = export_box(v);
    const std::size_t n = v.grains + v.wx.size();
    for (std::size_t k = 0; k < v.frames.size(); ++k) {
        const ViewFrame& f = v.frames[k];
        if (fmt == ExportFormat::lammps_dump) {
            // The layout of LAMMPS' `dump custom` with `dump_modify time yes`: OVITO maps the
            // columns by name (radius -> Radius, omegaz -> Angular Velocity.Z, ...).
            out << "ITEM: TIME\n"
                << text::format_significant(f.time, 17) << "\nITEM: TIMESTEP\n"
                << (f.step >= 0 ? f.step : static_cast<std::int64_t>(k))
                << "\nITEM: NUMBER OF ATOMS\n"
                << n << "\nITEM: BOX BOUNDS ff ff pp\n"
                << text::format_significant(b.xlo, 17) << ' ' << text::format_significant(b.xhi, 17)
                << '\n'
                << text::format_significant(b.ylo, 17) << ' ' << text::format_significant(b.yhi, 17)
                << '\n'
                << text::format_significant(b.zlo, 17) << ' ' << text::format_significant(b.zhi, 17)
                << '\n'
                << "ITEM: ATOMS id type x y z vx vy vz radius mass omegaz\n";
            each_particle(v, f, [&](std::size_t i, bool wall, const Particle& p) {
                out << i + 1 << ' ' << (wall ? 2 : 1) << ' ' << text::format_significant(p.x, 17)
                    << ' ' << text::format_significant(p.y, 17) << " 0 "
                    << text::format_significant(p.vx, 17) << ' '
                    << text::format_significant(p.vy, 17) << " 0 "
                    << text::format_significant(p.r, 17) << ' ' << text::format_significant(p.m, 17)
                    << ' ' << text::format_significant(p.w, 17) << '\n';
            });
        } else {
            // Extended XYZ, read by ASE (ase.io.read(..., index=':')) and OVITO: species are
            // element symbols (ASE accepts nothing else; docs/viewing.md says which stands for
            // what), velocities both as `velo` (OVITO's Velocity) and as ASE's own arrays
            // `momenta` and `masses` (Atoms.get_velocities() = momenta / masses), `wall` 0 or 1.
            // The cell as Lattice (its three vectors) and Origin; pbc none (the container has
            // walls, the z extent is nominal).
            out << n << "\nLattice=\"" << text::format_significant(b.xhi - b.xlo, 17) << " 0 0 0 "
                << text::format_significant(b.yhi - b.ylo, 17) << " 0 0 0 "
                << text::format_significant(b.zhi - b.zlo, 17) << "\" Origin=\""
                << text::format_significant(b.xlo, 17) << ' ' << text::format_significant(b.ylo, 17)
                << ' ' << text::format_significant(b.zlo, 17) << "\" Properties=" << kXyzProperties
                << " Time=" << text::format_significant(f.time, 17)
                << " Timestep=" << (f.step >= 0 ? f.step : static_cast<std::int64_t>(k))
                << " pbc=\"F F F\"\n";
            each_particle(v, f, [&](std::size_t, bool wall, const Particle& p) {
                out << (wall ? kXyzWallSpecies : kXyzGrainSpecies) << ' '
                    << text::format_significant(p.x, 17) << ' ' << text::format_significant(p.y, 17)
                    << " 0 " << text::format_significant(p.vx, 17) << ' '
                    << text::format_significant(p.vy, 17) << " 0 "
                    << text::format_significant(p.m * p.vx, 17) << ' '
                    << text::format_significant(p.m * p.vy, 17) << " 0 "
                    << text::format_significant(p.m, 17) << ' ' << text::format_significant(p.r, 17)
                    << ' ' << text::format_significant(p.w, 17) << ' ' << (wall ? 1 : 0) << '\n';
            });
        }
    }
}

} // namespace gs::analysis
