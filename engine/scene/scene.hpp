// Scene: the plain, validated description of one run (docs/model.md §1). Parsing lives in
// scene_yaml.hpp; derived constants (masses, kernel parameters, dt for `auto`) in
// engine/run/setup.hpp. All quantities are cgs: cm, g, s.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "engine/contact/choices.hpp"

namespace gs::engine {

/// Uniform radius distribution [min, max] (cm). min == max gives a monodisperse set.
struct RadiusRange {
    double min = 0.6;
    double max = 1.4;
};

/// Contact coefficients at grain-wall contacts (wall particles and flat walls) that differ from
/// the grain-grain ones in MaterialSpec; an empty value means "same as the material".
struct WallMaterial {
    std::optional<double> mu;      // Coulomb coefficient
    std::optional<double> gamma_n; // normal damping, g/(cm s)
    std::optional<double> gamma_s; // Haff-Werner damping, 1/s
    std::optional<double> gamma_t; // Cundall-Strack tangential damping, 1/s
};

enum class BottomKind { particles, flat }; // container.bottom

/// The box: side walls at x = 0 and x = width (centre lines of the wall particles, container
/// frame), bottom row centred on y = 0. The side walls are particle-lined up to `wall_height`
/// and continue upward as flat walls of the same material (infinite height in effect).
struct ContainerSpec {
    double width = 100.0;       // cm, distance between the side-wall centre lines
    double wall_height = 120.0; // cm, height of the particle-lined part of the side walls
    RadiusRange wall_radii;     // cm, radius distribution of the wall particles
    bool flat_backing = true;   // flat wall above the particle-lined part
    double wall_gap = 0.0; // cm, surface gap between neighbouring wall particles (< 0: overlap)
    WallMaterial material; // overrides at grain-wall contacts
    /// The bottom between the two corner particles: a row of wall particles (by default drawn
    /// like the side walls' and spaced alike; bottom_radii and bottom_gap set its own), or a flat
    /// floor of the same material at y = the mean wall radius (the flat side walls' offset).
    BottomKind bottom = BottomKind::particles;
    std::optional<double> bottom_radii_min, bottom_radii_max; // cm; empty: as wall_radii
    std::optional<double> bottom_gap;                         // cm; empty: as wall_gap

    /// The bottom row's radius distribution and gap, resolved.
    RadiusRange bottom_radii() const {
        return {bottom_radii_min.value_or(wall_radii.min),
                bottom_radii_max.value_or(wall_radii.max)};
    }
    double bottom_spacing() const { return bottom_gap.value_or(wall_gap); }
    /// Smallest and largest radius of any wall particle (side walls and bottom row).
    double min_wall_radius() const {
        return bottom == BottomKind::particles ? std::min(wall_radii.min, bottom_radii().min)
                                               : wall_radii.min;
    }
    double max_wall_radius() const {
        return bottom == BottomKind::particles ? std::max(wall_radii.max, bottom_radii().max)
                                               : wall_radii.max;
    }
    /// Height of the flat floor (BottomKind::flat): the mean wall radius.
    double floor_height() const { return 0.5 * (wall_radii.min + wall_radii.max); }
};

/// Mass of a grain of radius R: a sphere, rho 4/3 pi R^3 (docs/model.md §1.2), or a disc of a
/// fixed thickness h, rho pi R^2 h, with h = (4/3) <R^3>/<R^2> over the radius distribution so
/// that the mean grain mass is the sphere model's (grain_mass() in engine/run/setup.hpp).
enum class MassModel { sphere, disc };

struct GrainSpec {
    int count = 1000;
    RadiusRange radii;    // cm
    double density = 2.0; // g/cm^3
    MassModel mass = MassModel::sphere;
    double inertia_factor = 0.4; // I/(m R^2): 0.4 spheres, 0.5 discs
    /// Start with neighbours overlapping: lattice spacing (2 - start_overlap) R_max, so two R_max
    /// grains overlap by start_overlap R_max; 0 = the loose lattice (spacing 2.07 R_max).
    double start_overlap = 0.0;
};

enum class ClampPolicy { zero, none }; // attractive normal force: clamp at 0 or keep (§1.3)
/// Tangential force law (engine/contact/choices.hpp, registry.hpp): none; Haff-Werner with the
/// consistent signs (§1.4); Haff-Werner with the paper's printed torque signs (§1.4, §7.1);
/// Cundall-Strack spring with Coulomb limit (§1.4b).
using contact::TangentialLaw;
enum class WallMeff { pair, grain }; // m_eff of the HW term at wall contacts (§1.4, §7.4)

struct MaterialSpec {
    double y_eff = 1.0e8;   // Y/(1-nu^2), dyn/cm^2
    double gamma_n = 1.0e3; // normal damping, g/(cm s): B = gamma_n / y_eff; 0 = elastic kernel
    double gamma_s = 1.0e3; // tangential (Haff-Werner) damping, 1/s
    double mu = 0.5; // Coulomb friction coefficient; mu or gamma_s = 0 -> no tangential kernel
    ClampPolicy clamp = ClampPolicy::zero;
    TangentialLaw tangential = TangentialLaw::haff_werner;
    // Cundall-Strack: k_t = k_t_ratio * k_n,lin, k_n,lin = dF_el/dxi at the pair's Hertz maximum
    // overlap for a head-on impact at the drive's peak speed (setup.hpp, tangential_stiffness);
    // 2/7 matches the stuck tangential period of two equal spheres (I = 0.4 m R^2) to the normal.
    double k_t_ratio = 2.0 / 7.0;
    double gamma_t =
        1.0e3; // Cundall-Strack tangential damping, 1/s: F = -k_t zeta - gamma_t m_eff g_t
    WallMeff wall_meff = WallMeff::pair;
    /// Rolling resistance: an index into contact::RollingParts (registry.hpp), 0 = none.
    int rolling = 0;
    /// Parameters of the parts that declare their own scene keys (docs/contact-laws.md).
    /// (contact::PartParams behind a box: registry.hpp is not needed to hold a scene).
    contact::PartParamsBox parts;
};

/// Container motion x_box(t) = amplitude sin(2 pi frequency t), horizontal.
struct DriveSpec {
    double amplitude = 4.0;  // cm
    double frequency = 10.0; // Hz
};

enum class IntegratorKind { gear6, verlet };

struct IntegratorSpec {
    IntegratorKind kind = IntegratorKind::gear6;
    bool dt_auto = false;
    double dt = 2.0e-5; // s; used when !dt_auto
    double dt_fraction =
        0.02; // dt = dt_fraction * shortest Hertz contact time at the drive velocity
};

struct NeighborSpec {
    double skin = 0.8; // cm; list rebuilt when the largest displacement exceeds skin/2
};

/// Settling before the drive starts: gravity only, until every grain is slower than v_rest.
struct SettleSpec {
    double gamma_n = 1.0e4; // normal damping while settling (the scene's own value is used after)
    double v_rest = 1.0;    // cm/s: at rest when max |v| < v_rest (checked every check_interval)
    double check_interval = 0.01; // s
    double max_time = 10.0;       // s: not at rest by then -> the run fails with a diagnosis
};

/// Sequential stopping of the averaging (engine/run/stopping.hpp): none (the fixed schedule),
/// se (the indicator's standard error below `se`) or sign (its sign decided at `alpha`).
enum class StopRule { none, se, sign };
enum class StopComponent { uy, ux };

struct StopSpec {
    StopRule rule = StopRule::none;
    StopComponent component = StopComponent::uy;
    double x_min = 0, x_max = 0; // cm: the indicator's region, folded about the box centre
    double y_min = 0, y_max = 0; // cm
    double se = 0.01;            // rule se: target standard error, cm per snapshot interval
    double alpha = 0.01;         // rule sign: error probability over all looks
    int min_cycles = 50;         // averaged cycles before the first look
};

struct ScheduleSpec {
    SettleSpec settle;
    StopSpec stop;
    int transient_cycles = 50;
    int averaged_cycles = 200;
    int snapshots_per_cycle = 2; // field snapshots per cycle, at phases k / snapshots_per_cycle
    double snapshot_phase = 0.0; // drive phase (in cycles, [0, 1)) of the first snapshot
    int checkpoint_every = 0;    // cycles between checkpoints (engine/io/checkpoint.hpp); 0 = off
};

struct OutputSpec {
    double field_cell = 2.0;     // cm, cell edge of the displacement field
    double field_height = 100.0; // cm, top of the field grid (container frame, from y = 0)
    int block_cycles = 10;       // cycles per block for the standard errors
    bool ledger = true;          // energy ledger, one row per cycle
    int snapshot_every = 0;      // cycles between particle snapshots; 0 = none
};

struct GuardSpec {
    // Stop when xi > fraction * min(R_i, R_j). A grain falling back from the highest the drive
    // throws it lands at <= 3 v0 (754 cm/s for the paper's drive): xi <= 0.43 R. The few grains
    // accelerated between the two shaken flat walls above the lining hit at up to ~4400 cm/s
    // (seen in the damping sweep and in a 60 cm box at the paper's settings): xi = 1.5-1.75 R. The
    // default is the largest the schema allows, 2 R (flat-wall impacts to ~6000 cm/s, wall
    // particles to ~5000 cm/s); derivation in docs/validation.md, "Stability guard".
    double max_overlap_fraction = 2.0;
    double max_height = 1.0e5; // cm: a grain above this is treated as lost
    // Stop when the energy ledger's residual exceeds this fraction of the wall work at a cycle
    // end (with output.ledger): an integration that creates or destroys energy, e.g. Gear-6 past
    // its damping-stability limit, where no overlap or NaN shows it (ledger residual 0.5 of the
    // wall work on the paper scene at dt = 2e-5). Stable steps give < 1e-3.
    double max_ledger_residual = 0.05;
};

/// What a scene runs: the shaken bed (default), or a probe of the contact law alone.
enum class ProbeKind { none, collision };

/// A head-on two-body collision without gravity or friction (docs/model.md §2.5(c)), run with the
/// scene's material (y_eff, gamma_n, clamp), grain density and integrator, and compared with the
/// exact collision ODE; `repeat` timed repetitions give the cost per collision. The container,
/// grains, drive and schedule keys are then unused.
struct ProbeSpec {
    ProbeKind kind = ProbeKind::none;
    double r1 = 1.0, r2 = 1.0;            // cm; body 2 is a wall particle if `wall`
    bool wall = false;                    // body 2 immovable (m_eff = m_1)
    double velocity = 251.32741228718345; // cm/s approach speed: the paper's 2 pi A f
    int repeat = 21;                      // timed repetitions (median per collision)
};

struct Scene {
    std::string source; // file the scene came from (for messages and provenance)
    std::string name = "scene";
    ContainerSpec container;
    GrainSpec grains;
    MaterialSpec material;
    double gravity = 981.0; // cm/s^2, acting in -y
    DriveSpec drive;
    IntegratorSpec integrator;
    NeighborSpec neighbor;
    ScheduleSpec schedule;
    OutputSpec output;
    GuardSpec guard;
    ProbeSpec probe;
    std::uint64_t seed = 1;
};

} // namespace gs::engine
