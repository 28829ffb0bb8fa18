// Two engine probes used by the CLI and the tests: a head-on two-body collision measured in the
// engine itself (`study collide`, docs/model.md §2.5(c)), and the time-loop benchmark on a shaken
// scene (`study bench`).
#pragma once

#include <string>

#include "engine/run/simulation.hpp"
#include "engine/scene/scene.hpp"

namespace gs::engine {

struct CollideSpec {
    double r1 = 1.0, r2 = 1.0; // cm
    double v = 251.327;        // cm/s, relative normal approach speed
    double gamma_n = 1.0e3;    // g/(cm s)
    double y_eff = 1.0e8;      // dyn/cm^2
    double density = 2.0;      // g/cm^3 (spheres)
    bool wall = false;         // body 2 is a kinematic wall particle at rest
    bool clamp = true;
    IntegratorKind integrator = IntegratorKind::gear6;
    double dt = 2.0e-5;            // s
    double overlap_fraction = 1.0; // guard: stop when xi > fraction * min(r1, r2)
};

struct CollideResult {
    double eps = 0;          // restitution: -(v_rel . n after) / v
    double contact_time = 0; // s, while the (clamped) force is positive, interpolated
    double xi_max = 0;       // cm, largest overlap seen at a step
    long steps = 0;
};

/// One head-on collision, no gravity, no friction; runs until the bodies separate.
CollideResult collide(const CollideSpec& c);

/// The scene's collision probe (scene `probe.kind: collision`, docs/scene-file.md): one
/// collision as collide() with the scene's material, density, integrator and dt, compared with
/// the exact collision ODE (gs::theory::exact_collision), then probe.repeat timed repetitions.
/// Writes opts.out_file (group /observables/collision) like a run; throws InputError for a scene
/// the probe cannot run (e.g. a tangential law is irrelevant, but gamma_n must be finite).
RunSummary run_collision_probe(const Scene& s, const RunOptions& opts);

struct BenchResult {
    double us_per_step = 0;     // wall clock
    double cpu_us_per_step = 0; // process CPU time: less inflated by other jobs on the cores
    double ns_per_particle_step = 0;
    double contacts_per_step = 0;
    double pairs_per_step = 0; // listed pairs (grain-grain and grain-wall particle)
    long particles = 0;        // grains + wall particles
    long steps = 0;
    long rebuilds = 0;           // neighbour-list rebuilds during the timed steps
    std::size_t state_bytes = 0; // Engine::state_bytes() after the timed steps
    std::string integrator;
    std::string law;
    double dt = 0;
};

/// Settle the scene, shake it for warm_cycles, then time `steps` steps of the shaken state (10
/// timed chunks; contacts are counted between chunks, outside the timing). Ledger as the scene.
BenchResult bench(const Scene& s, long steps, double warm_cycles);

} // namespace gs::engine
