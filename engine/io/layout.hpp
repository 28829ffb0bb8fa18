// The on-disk layout, in one place for writers and readers alike: the HDF5 groups, datasets and
// attribute names of a run file (docs/run-file.md) and the names in a results folder
// (<out>/index.csv, <out>/runs/<id>/run.h5, <out>/analysis/).
#pragma once

#include <string>

namespace gs::engine::layout {

// --- results folder -------------------------------------------------------------------------
inline constexpr char kIndexCsv[] = "index.csv";          // one row per run of a study
inline constexpr char kDesignCsv[] = "design.csv";        // one row per design row (sampled)
inline constexpr char kSweepCopy[] = "sweep.yaml";        // the sweep file the folder belongs to
inline constexpr char kRunsDir[] = "runs";                // one subfolder per run id
inline constexpr char kRunFile[] = "run.h5";              // a complete run
inline constexpr char kFailedRunFile[] = "run.failed.h5"; // what a failed run computed
inline constexpr char kFailureYaml[] = "failure.yaml";    // the runner's record of a failure
inline constexpr char kAnalysisDir[] = "analysis";        // `study analyze` output by default
inline constexpr char kTmpSuffix[] = ".tmp";              // a file being written (engine/io)
inline constexpr char kXdmfSuffix[] = ".xdmf"; // the XDMF sidecar of a run file (engine/io/xdmf)

// --- run file: groups -----------------------------------------------------------------------
inline constexpr char kH5md[] = "/h5md";
inline constexpr char kParameters[] = "/parameters";
inline constexpr char kProvenance[] = "/provenance";
inline constexpr char kDisplacement[] = "/fields/displacement";
inline constexpr char kEnergy[] = "/observables/energy";
inline constexpr char kSettle[] = "/observables/settle";
inline constexpr char kRunStats[] = "/observables/run";
inline constexpr char kCollision[] = "/observables/collision";
inline constexpr char kGrains[] = "/particles/grains";
inline constexpr char kGrainsFinal[] = "/particles/grains/final";
inline constexpr char kGrainPositions[] = "/particles/grains/position"; // frames
inline constexpr char kGrainVelocities[] = "/particles/grains/velocity";
inline constexpr char kWalls[] = "/particles/walls";

// --- run file: datasets ---------------------------------------------------------------------
inline constexpr char kSceneDataset[] = "/parameters/scene"; // the canonical scene YAML
inline constexpr char kGrainRadius[] = "/particles/grains/radius";
inline constexpr char kGrainMass[] = "/particles/grains/mass";
inline constexpr char kFinalPosition[] = "/particles/grains/final/position";
inline constexpr char kFinalVelocity[] = "/particles/grains/final/velocity";
inline constexpr char kFinalOmega[] = "/particles/grains/final/omega";
inline constexpr char kFramePositions[] = "/particles/grains/position/value";
inline constexpr char kFrameTimes[] = "/particles/grains/position/time";
inline constexpr char kFrameSteps[] = "/particles/grains/position/step";
inline constexpr char kFrameVelocities[] = "/particles/grains/velocity/value";
inline constexpr char kFrameOmegas[] = "/particles/grains/omega/value"; // [frames][N], rad/s
inline constexpr char kWallX0[] = "/particles/walls/x0";
inline constexpr char kWallY[] = "/particles/walls/y";
inline constexpr char kWallRadius[] = "/particles/walls/radius";
// Members of kDisplacement ([ny][nx] datasets).
inline constexpr char kFieldUx[] = "ux";
inline constexpr char kFieldUy[] = "uy";
inline constexpr char kFieldUxSe[] = "ux_se";
inline constexpr char kFieldUySe[] = "uy_se";
inline constexpr char kFieldSamples[] = "samples";
inline constexpr char kFieldBlocks[] = "blocks";
inline constexpr char kFieldAreaFraction[] = "area_fraction";
inline constexpr char kFieldJx[] = "jx";
inline constexpr char kFieldJy[] = "jy";
inline constexpr char kFieldFluxX[] = "face_flux_x";    // [ny][nx + 1], g per interval
inline constexpr char kFieldFluxY[] = "face_flux_y";    // [ny + 1][nx]
inline constexpr char kFieldMassMean[] = "mass_mean";   // [ny][nx], g
inline constexpr char kFieldMassStart[] = "mass_start"; // at the first snapshot
inline constexpr char kFieldMassEnd[] = "mass_end";     // at the last snapshot
// Per-block means, [blocks][...]: a subgroup of kDisplacement.
inline constexpr char kBlockMeans[] = "/fields/displacement/block_means";
inline constexpr char kBlockFluxX[] = "face_flux_x"; // [blocks][ny][nx + 1]
inline constexpr char kBlockFluxY[] = "face_flux_y"; // [blocks][ny + 1][nx]
inline constexpr char kBlockUx[] = "ux";             // [blocks][ny][nx], NaN without samples
inline constexpr char kBlockUy[] = "uy";
inline constexpr char kBlockSamples[] = "samples";
// Members of kEnergy (one row per cycle).
inline constexpr char kEnergyTime[] = "time";
inline constexpr char kEnergyKinTrans[] = "kinetic_translation";
inline constexpr char kEnergyKinRot[] = "kinetic_rotation";
inline constexpr char kEnergyPotential[] = "potential";
inline constexpr char kEnergyElastic[] = "elastic";
inline constexpr char kEnergyWallWork[] = "wall_work";
inline constexpr char kEnergyDissNormal[] = "dissipated_normal";
inline constexpr char kEnergyDissTangential[] = "dissipated_tangential";
inline constexpr char kEnergyResidual[] = "residual";

// --- run file: attributes -------------------------------------------------------------------
// Of kProvenance.
inline constexpr char kStatus[] = "status";     // "complete" or "failed"
inline constexpr char kError[] = "error";       // the guard's or the failure's message
inline constexpr char kComplete[] = "complete"; // 1 on a complete run only
inline constexpr char kWallSeconds[] = "wall_seconds";
inline constexpr char kSteps[] = "steps";
inline constexpr char kStopTime[] = "stop_time";         // failed runs: simulated time of the stop
inline constexpr char kStopPhase[] = "stop_phase";       // failed runs: "settle" or "shake"
inline constexpr char kResumedAt[] = "resumed_at_cycle"; // resumed from a checkpoint after N cycles
inline constexpr char kRunId[] = "run_id";               // set by the study runner
// Of kParameters.
inline constexpr char kDt[] = "dt";
inline constexpr char kIntegrator[] = "integrator";
inline constexpr char kGammaN[] = "gamma_n";
inline constexpr char kSeed[] = "seed";
// Of kDisplacement.
inline constexpr char kFieldNx[] = "nx";
inline constexpr char kFieldNy[] = "ny";
inline constexpr char kFieldCellSize[] = "cell_size";
inline constexpr char kFieldSnapshots[] = "snapshots";
inline constexpr char kFieldIntervals[] = "intervals";
inline constexpr char kFieldBlockCycles[] = "block_cycles";
inline constexpr char kBlockCount[] = "blocks";              // of kBlockMeans
inline constexpr char kBlockIntervals[] = "block_intervals"; // of kBlockMeans
// Of kEnergy.
inline constexpr char kE0[] = "e0";
// Of kSettle.
inline constexpr char kSettleTime[] = "time";

/// "<group>/<member>".
inline std::string member(const char* group, const char* name) {
    return std::string(group) + "/" + name;
}

} // namespace gs::engine::layout
