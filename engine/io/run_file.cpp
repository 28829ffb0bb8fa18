// Run-file writer (see run_file.hpp): header, displacement field, energy ledger, settling and
// run counters, particles and frames.
#include "engine/io/run_file.hpp"

#include <unistd.h>

#include <cstdint>
#include <span>

#include "engine/core/clock.hpp"
#include "engine/core/version.hpp"
#include "engine/io/layout.hpp"
#include "engine/observe/field.hpp"
#include "engine/observe/frames.hpp"
#include "engine/observe/ledger.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/state/settle.hpp"

namespace gs::engine {

namespace L = layout;

namespace {

std::string host_name() {
    char buf[256] = {0};
    if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
    return buf;
}

void write_field(io::RunFileWriter& w, const Scene& s, const DisplacementField& field) {
    const DisplacementField::Result f = field.result();
    const std::vector<std::size_t> dims = {static_cast<std::size_t>(field.ny()),
                                           static_cast<std::size_t>(field.nx())};
    const char* g = L::kDisplacement;
    w.create_group(g);
    auto put = [&](const char* name, const std::vector<double>& v, const char* unit) {
        const std::string path = L::member(g, name);
        w.write(path, v, dims);
        w.attr(path, "unit", std::string(unit));
    };
    put(L::kFieldUx, f.ux, "cm");
    put(L::kFieldUy, f.uy, "cm");
    put(L::kFieldUxSe, f.ux_se, "cm");
    put(L::kFieldUySe, f.uy_se, "cm");
    put(L::kFieldSamples, f.samples, "1");
    put(L::kFieldBlocks, f.blocks, "1");
    put(L::kFieldAreaFraction, f.area_fraction, "1");
    put(L::kFieldJx, f.jx, "g/cm");
    put(L::kFieldJy, f.jy, "g/cm");
    w.attr(g, L::kFieldCellSize, field.cell());
    w.attr(g, L::kFieldNx, static_cast<std::int64_t>(field.nx()));
    w.attr(g, L::kFieldNy, static_cast<std::int64_t>(field.ny()));
    w.attr(g, "x0", 0.0);
    w.attr(g, "y0", 0.0);
    w.attr(g, L::kFieldSnapshots, static_cast<std::int64_t>(field.snapshots()));
    w.attr(g, L::kFieldIntervals, static_cast<std::int64_t>(field.intervals()));
    w.attr(g, "outside_samples", static_cast<std::int64_t>(field.outside()));
    w.attr(g, "snapshots_per_cycle", static_cast<std::int64_t>(s.schedule.snapshots_per_cycle));
    w.attr(g, "block_cycles", static_cast<std::int64_t>(s.output.block_cycles));
    w.attr(g, "frame", std::string("container"));
    w.attr(g, "meaning",
           std::string("mean displacement per snapshot interval, binned at the "
                       "interval's start; row-major [iy][ix], iy = 0 at y = 0"));
    // Exact face fluxes and the cells' mass content (the storage term of their balance).
    const auto nx = static_cast<std::size_t>(field.nx()), ny = static_cast<std::size_t>(field.ny());
    auto put_dims = [&](const char* group, const char* name, const std::vector<double>& v,
                        std::vector<std::size_t> d, const char* unit, const char* meaning) {
        const std::string path = L::member(group, name);
        w.write(path, v, std::move(d));
        w.attr(path, "unit", std::string(unit));
        w.attr(path, "meaning", std::string(meaning));
    };
    put_dims(g, L::kFieldFluxX, f.flux_x, {ny, nx + 1}, "g",
             "mass per snapshot interval crossing x = i cell_size in +x, [iy][i]");
    put_dims(g, L::kFieldFluxY, f.flux_y, {ny + 1, nx}, "g",
             "mass per snapshot interval crossing y = j cell_size in +y, [j][ix]");
    put_dims(g, L::kFieldMassMean, f.mass_mean, {ny, nx}, "g",
             "time-averaged mass of the grains centred in the cell");
    put_dims(g, L::kFieldMassStart, f.mass_start, {ny, nx}, "g",
             "mass of the grains centred in the cell at the first snapshot");
    put_dims(g, L::kFieldMassEnd, f.mass_end, {ny, nx}, "g",
             "mass of the grains centred in the cell at the last snapshot");
    // Per-block means (blocks of block_cycles cycles; a trailing partial block is not stored).
    const auto nb = static_cast<std::size_t>(field.complete_blocks());
    const char* b = L::kBlockMeans;
    w.create_group(b);
    w.attr(b, L::kBlockCount, static_cast<std::int64_t>(nb));
    w.attr(b, L::kBlockIntervals, static_cast<std::int64_t>(field.block_intervals()));
    put_dims(b, L::kBlockFluxX, field.block_flux_x(), {nb, ny, nx + 1}, "g",
             "block mean of face_flux_x, [block][iy][i]");
    put_dims(b, L::kBlockFluxY, field.block_flux_y(), {nb, ny + 1, nx}, "g",
             "block mean of face_flux_y, [block][j][ix]");
    put_dims(b, L::kBlockUx, field.block_ux(), {nb, ny, nx}, "cm",
             "block mean of the binned ux (NaN without samples in the block)");
    put_dims(b, L::kBlockUy, field.block_uy(), {nb, ny, nx}, "cm",
             "block mean of the binned uy (NaN without samples in the block)");
    put_dims(b, L::kBlockSamples, field.block_samples(), {nb, ny, nx}, "1",
             "displacement samples of the cell in the block");
}

void write_ledger(io::RunFileWriter& w, const EnergySeries& led, double e0) {
    const char* l = L::kEnergy;
    w.create_group(l);
    auto row = [&](const char* name, const std::vector<double>& v, const char* unit) {
        const std::string path = L::member(l, name);
        w.write(path, v, {v.size()});
        w.attr(path, "unit", std::string(unit));
    };
    row(L::kEnergyTime, led.time, "s");
    row(L::kEnergyKinTrans, led.kin_t, "erg");
    row(L::kEnergyKinRot, led.kin_r, "erg");
    row(L::kEnergyPotential, led.pot, "erg");
    row(L::kEnergyElastic, led.el, "erg");
    row(L::kEnergyWallWork, led.work, "erg");
    row(L::kEnergyDissNormal, led.dn, "erg");
    row(L::kEnergyDissTangential, led.dt_, "erg");
    row(L::kEnergyResidual, led.res, "erg");
    w.attr(l, L::kE0, e0);
    w.attr(l, "meaning",
           std::string("residual = E_kin + E_rot + E_pot + E_el - (e0 + wall_work - "
                       "dissipated_normal - dissipated_tangential); time from drive start"));
}

/// Radii, masses, final state (container frame), walls, optional frames.
void write_particles(io::RunFileWriter& w, const System& sys, const Frames& frames) {
    const Particles& p = sys.p;
    const auto ng = static_cast<std::size_t>(p.ng);
    // Every dataset with a unit carries it as a "unit" attribute (docs/run-file.md).
    auto unit = [&](const char* path, const char* u) { w.attr(path, "unit", std::string(u)); };
    w.create_group(L::kGrains);
    w.write(L::kGrainRadius, std::span<const double>(p.radius.data(), ng), {ng});
    unit(L::kGrainRadius, "cm");
    w.write(L::kGrainMass, std::span<const double>(p.mass.data(), ng), {ng});
    unit(L::kGrainMass, "g");
    Frames last;
    last.add(sys);
    w.create_group(L::kGrainsFinal);
    w.write(L::kFinalPosition, last.xy, {ng, 2});
    unit(L::kFinalPosition, "cm");
    w.write(L::kFinalVelocity, last.v, {ng, 2});
    unit(L::kFinalVelocity, "cm/s");
    w.write(L::kFinalOmega, last.omega, {ng});
    unit(L::kFinalOmega, "rad/s");
    w.attr(L::kGrainsFinal, "time", last.time[0]);
    w.attr(L::kGrainsFinal, "time_unit", std::string("s"));
    if (frames.count() > 0) {
        w.create_group(L::kGrainPositions);
        w.write(L::kFramePositions, frames.xy, {frames.count(), ng, 2});
        unit(L::kFramePositions, "cm");
        w.write(L::kFrameTimes, frames.time, {frames.count()});
        unit(L::kFrameTimes, "s");
        w.write(L::kFrameSteps, frames.step, {frames.count()});
        w.write(L::kFrameVelocities, frames.v, {frames.count(), ng, 2});
        unit(L::kFrameVelocities, "cm/s");
        w.write(L::kFrameOmegas, frames.omega, {frames.count(), ng});
        unit(L::kFrameOmegas, "rad/s");
    }
    const std::size_t nw = static_cast<std::size_t>(p.walls());
    w.create_group(L::kWalls);
    w.write(L::kWallX0, std::span<const double>(p.wall_x0.data(), nw), {nw});
    unit(L::kWallX0, "cm");
    w.write(L::kWallY, std::span<const double>(p.y.data() + ng, nw), {nw});
    unit(L::kWallY, "cm");
    w.write(L::kWallRadius, std::span<const double>(p.radius.data() + ng, nw), {nw});
    unit(L::kWallRadius, "cm");
}

} // namespace

void write_run_header(io::RunFileWriter& w, const Scene& s, const Provenance& extra,
                      const RunHeader& h) {
    w.create_group(L::kH5md);
    const double h5md_version[2] = {1, 1};
    w.attr(L::kH5md, "version", std::span<const double>(h5md_version, 2));
    w.attr(L::kH5md, "creator", std::string("grainshake"));
    w.attr(L::kH5md, "creator_version", std::string(build::version));

    const char* par = L::kParameters;
    w.create_group(par);
    w.write_string(L::kSceneDataset, to_scene_text(s));
    w.attr(par, L::kGammaN, s.material.gamma_n);
    w.attr(par, "gamma_s", s.material.gamma_s);
    w.attr(par, "mu", s.material.mu);
    w.attr(par, "y_eff", s.material.y_eff);
    w.attr(par, "amplitude", s.drive.amplitude);
    w.attr(par, "frequency", s.drive.frequency);
    w.attr(par, "width", s.container.width);
    w.attr(par, "grains", static_cast<std::int64_t>(s.grains.count));
    w.attr(par, L::kDt, h.dt);
    w.attr(par, L::kIntegrator, h.integrator);
    w.attr(par, "contact_law", h.law);
    w.attr(par, L::kSeed, static_cast<std::int64_t>(s.seed));

    const char* pro = L::kProvenance;
    w.create_group(pro);
    w.attr(pro, "engine_version", std::string(build::version));
    w.attr(pro, "model_version", static_cast<std::int64_t>(build::model_version));
    w.attr(pro, "git_revision", std::string(build::git_revision));
    w.attr(pro, "compiler", std::string(build::compiler));
    w.attr(pro, "build_type", std::string(build::build_type));
    w.attr(pro, "host", host_name());
    w.attr(pro, "scene_file", s.source);
    w.attr(pro, L::kSeed, static_cast<std::int64_t>(s.seed));
    w.attr(pro, "start_time", h.start);
    w.attr(pro, "end_time", utc_now());
    w.attr(pro, L::kWallSeconds, h.wall);
    w.attr(pro, L::kSteps, static_cast<std::int64_t>(h.steps));
    w.attr(pro, L::kStatus, h.status);
    w.attr(pro, L::kError, h.error);
    for (const auto& [k, v] : extra)
        w.attr(pro, k, v);
}

void write_run_file(io::RunFileWriter& w, const RunRecord& r) {
    const Scene& s = r.scene;
    write_run_header(w, s, r.provenance, r.header);
    write_field(w, s, r.field);
    if (s.output.ledger) write_ledger(w, r.ledger, r.sys.ledger.e0);
    w.create_group(L::kSettle);
    w.attr(L::kSettle, L::kSettleTime, r.settle.time);
    w.attr(L::kSettle, "steps", static_cast<std::int64_t>(r.settle.steps));
    w.attr(L::kSettle, "max_speed", r.settle.max_speed);
    w.create_group(L::kRunStats);
    w.attr(L::kRunStats, "rebuilds", static_cast<std::int64_t>(r.sys.nl.builds()));
    w.attr(L::kRunStats, "overflow_grains", static_cast<std::int64_t>(r.sys.nl.overflow_count()));
    write_particles(w, r.sys, r.frames);
}

std::string failed_path(const std::string& out_file) {
    const std::string ext = ".h5";
    if (out_file.size() > ext.size() && out_file.ends_with(ext))
        return out_file.substr(0, out_file.size() - ext.size()) + ".failed.h5";
    return out_file + ".failed";
}

} // namespace gs::engine
