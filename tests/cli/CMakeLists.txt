# Command-line tests of build/study (engine commands): exit codes, JSON output, guard stops.
set(STUDY $<TARGET_FILE:study>)
set(DATA ${CMAKE_SOURCE_DIR}/tests/data)
set(SCRATCH ${CMAKE_BINARY_DIR}/cli-scratch)

# A command line: exit status and a regular expression on its output. SCRATCH: the test's own
# folder under cli-scratch, emptied before the command runs; POST: a check run afterwards on it
# (as DIR).
function(gs_cli_test name)
  cmake_parse_arguments(T "" "EXPECT_EXIT;MATCH;NOMATCH;WORKDIR;DEPENDS;SCRATCH;POST" "COMMAND"
                        ${ARGN})
  if(NOT T_WORKDIR)
    set(T_WORKDIR ${CMAKE_SOURCE_DIR})
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=${T_COMMAND} -DEXPECT_EXIT=${T_EXPECT_EXIT}
                   -DMATCH=${T_MATCH} -DNOMATCH=${T_NOMATCH} -DWORKDIR=${T_WORKDIR}
                   -DCLEAN=${T_SCRATCH} -DDIR=${T_SCRATCH} -DPOST=${T_POST}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  if(T_DEPENDS)
    set_tests_properties(cli.${name} PROPERTIES DEPENDS "${T_DEPENDS}")
  endif()
endfunction()

gs_cli_test(help EXPECT_EXIT 0 MATCH "commands:" COMMAND ${STUDY}|--help)
gs_cli_test(no_args EXPECT_EXIT 2 MATCH "usage" COMMAND ${STUDY})
gs_cli_test(unknown_command EXPECT_EXIT 2 MATCH "unknown command" COMMAND ${STUDY}|frobnicate)
gs_cli_test(run_help EXPECT_EXIT 0 MATCH "--out" COMMAND ${STUDY}|run|--help)
gs_cli_test(bench_help EXPECT_EXIT 0 MATCH "--steps" COMMAND ${STUDY}|bench|--help)
gs_cli_test(collide_help EXPECT_EXIT 0 MATCH "--gamma-n" COMMAND ${STUDY}|collide|--help)
gs_cli_test(collide_missing EXPECT_EXIT 2 MATCH "required" COMMAND ${STUDY}|collide|--r1|1)
# collide_json: R = 1 on a wall particle, gamma_n = 1000, v = 251.327 cm/s, the default Gear-6 at
# 1e-5 s. The exact ODE (theory::exact_collision) gives eps = 0.9742289, t_c = 2.116021e-3 s; the
# engine must be within the contact's error budget (tests/physics/test_collisions.cpp,
# eps_budget: onset terms 5.6e-5 + 2.3e-5 = 7.9e-5; contact time 1e-3 t_c + dt/50 = 2.3e-6 s):
# eps in [0.974150, 0.974307], t_c in [0.0021137, 0.0021183] s.
gs_cli_test(collide_json EXPECT_EXIT 0 MATCH "\"eps\": 0\\.974(1[5-9]|2[0-9]|30)[0-9]*, \"contact_time\": 0\\.00211(3[7-9]|[4-7][0-9]|8[0-3])"
            COMMAND ${STUDY}|collide|--r1|1|--r2|1|--gamma-n|1000|--v|251.327|--wall|--json)
gs_cli_test(collide_bad_integrator EXPECT_EXIT 2 MATCH "gear6 or verlet"
            COMMAND ${STUDY}|collide|--r1|1|--r2|1|--gamma-n|1000|--v|100|--integrator|rk4)
gs_cli_test(run_missing_file EXPECT_EXIT 2 MATCH "no_such_scene.yaml"
            COMMAND ${STUDY}|run|no_such_scene.yaml)
gs_cli_test(run_bad_scene EXPECT_EXIT 2 MATCH "bad_gamma.yaml:[0-9]+: key 'material.gamma_n'"
            COMMAND ${STUDY}|run|${DATA}/bad/bad_gamma.yaml)
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep_inputs.cmake)
gs_cli_test(bench_json EXPECT_EXIT 0
            MATCH "\"us_per_step\": [0-9.]+, \"ns_per_particle_step\": [0-9.]+, \"contacts_per_step\": [0-9.]+, \"particles\": [0-9]+, \"steps\": 200, \"integrator\": \"verlet\", \"dt\": 2e-05"
            COMMAND ${STUDY}|bench|studies/scenes/small.yaml|--steps|200|--json)
gs_cli_test(bench_overrides EXPECT_EXIT 0 MATCH "\"integrator\": \"gear6\", \"dt\": 1e-05"
            COMMAND ${STUDY}|bench|studies/scenes/small.yaml|--steps|100|--integrator|gear6|--dt|1e-5|--json)
gs_cli_test(bench_bad_integrator EXPECT_EXIT 2 MATCH "gear6 or verlet"
            COMMAND ${STUDY}|bench|studies/scenes/small.yaml|--integrator|euler)
# Found under studies/ when not relative to the working directory.
gs_cli_test(run_small EXPECT_EXIT 0 MATCH "wrote .*run.h5" SCRATCH ${SCRATCH}/small
            COMMAND ${STUDY}|run|scenes/small.yaml|--out|${SCRATCH}/small|--quiet)
# A time step far beyond the stable one: the guard stops the run with a diagnosis, exit 1,
# and the partial data go to run.failed.h5 (never run.h5), checked in the same test on a folder
# it emptied first (no_result.cmake).
gs_cli_test(run_unstable EXPECT_EXIT 1 MATCH "stability guard stopped the run.*suggested dt"
            SCRATCH ${SCRATCH}/unstable POST ${CMAKE_CURRENT_SOURCE_DIR}/no_result.cmake
            COMMAND ${STUDY}|run|${DATA}/unstable.yaml|--out|${SCRATCH}/unstable|--quiet)
gs_cli_test(run_escape EXPECT_EXIT 1 MATCH "left the box" SCRATCH ${SCRATCH}/escape
            POST ${CMAKE_CURRENT_SOURCE_DIR}/no_result.cmake
            COMMAND ${STUDY}|run|${DATA}/escape.yaml|--out|${SCRATCH}/escape|--quiet)
# Global sensitivity from CSV files: a rank design crossed with a gamma_n grid.
gs_cli_test(gsa_rank EXPECT_EXIT 0 MATCH "rank, 2 factors, 1 responses, 2 grid points"
            SCRATCH ${SCRATCH}/gsa COMMAND ${STUDY}|gsa|--design|${DATA}/gsa/rank_design.csv|--responses|${DATA}/gsa/rank_responses.csv|--factors|material.mu,material.gamma_s|-o|${SCRATCH}/gsa)
gs_cli_test(gsa_missing_args EXPECT_EXIT 2 MATCH "needs --design and --responses" COMMAND ${STUDY}|gsa)
gs_cli_test(gsa_bad_factor EXPECT_EXIT 2 MATCH "rank_design.csv.*'nope' is not a column"
            COMMAND ${STUDY}|gsa|--design|${DATA}/gsa/rank_design.csv|--responses|${DATA}/gsa/rank_responses.csv|--factors|nope)
# Viewing (docs/viewing.md, docs/run-file.md): the sidecar beside run_small's run file; a run
# without frames refused naming the scene key that records them; the final state exported.
gs_cli_test(xdmf_beside_run EXPECT_EXIT 0 MATCH "<Xdmf Version=\"3.0\">.*Name=\"field\""
            COMMAND ${CMAKE_COMMAND}|-E|cat|${SCRATCH}/small/run.xdmf)
gs_cli_test(show_no_frames EXPECT_EXIT 2 MATCH "no particle frames \\(the scene key output\\.snapshot_every"
            COMMAND ${STUDY}|show|${SCRATCH}/small/run.h5|-o|${SCRATCH}/small/x.png)
gs_cli_test(export_no_frames EXPECT_EXIT 2 MATCH "output\\.snapshot_every"
            COMMAND ${STUDY}|export|${SCRATCH}/small/run.h5|--format|xyz)
gs_cli_test(export_final EXPECT_EXIT 0 MATCH "wrote .*final\\.dump: 1 frame of 150 grains and [0-9]+ wall particles \\(LAMMPS dump\\)"
            COMMAND ${STUDY}|export|${SCRATCH}/small/run.h5|--format|lammps-dump|--final|-o|${SCRATCH}/small/final.dump)
gs_cli_test(export_bad_format EXPECT_EXIT 2 MATCH "expected lammps-dump or xyz, got 'pdb'"
            COMMAND ${STUDY}|export|${SCRATCH}/small/run.h5|--format|pdb)
gs_cli_test(show_bad_colour EXPECT_EXIT 2 MATCH "expected radius, speed or spin"
            COMMAND ${STUDY}|show|${SCRATCH}/small/run.h5|--colour|mass)
gs_cli_test(show_missing_file EXPECT_EXIT 2 MATCH "nope\\.h5"
            COMMAND ${STUDY}|show|nope.h5)
set_tests_properties(cli.xdmf_beside_run cli.show_no_frames cli.export_no_frames cli.export_final
                     cli.export_bad_format cli.show_bad_colour PROPERTIES DEPENDS cli.run_small)

# --- issue 16: a new user's first hour -------------------------------------------------------
# study collide / study eta: production dt per integrator, --r2 defaulting to --r1, every
# missing option at once, no doubled "study collide:" prefix, eps > 1 refused, too few steps
# per contact warned about, eta from a scene, v* explained, help defaults in shortest form.
gs_cli_test(collide_missing_all EXPECT_EXIT 2
            MATCH "missing the required options --r1, --gamma-n, --v"
            NOMATCH "study collide: study collide" COMMAND ${STUDY}|collide)
gs_cli_test(collide_no_double_prefix EXPECT_EXIT 2 MATCH "^study collide: --gamma-n must be"
            NOMATCH "study collide: study collide"
            COMMAND ${STUDY}|collide|--r1|1|--gamma-n|-1|--v|100)
gs_cli_test(collide_r2_default_gear6_dt EXPECT_EXIT 0
            MATCH "\"eps\": 0\\.97424[0-9]*, \"contact_time\": 0\\.00211.*\"dt\": 1e-05"
            COMMAND ${STUDY}|collide|--r1|1|--gamma-n|1000|--v|251.327|--wall|--json)
gs_cli_test(collide_verlet_dt EXPECT_EXIT 0 MATCH "\"dt\": 3e-05"
            COMMAND ${STUDY}|collide|--r1|1|--gamma-n|1000|--v|251.327|--integrator|verlet|--json)
gs_cli_test(collide_eps_above_one EXPECT_EXIT 1
            MATCH "eps = 6\\.[0-9]+ > 1: the integration created energy.*spans 1\\.1 steps"
            COMMAND ${STUDY}|collide|--r1|1|--gamma-n|1000|--v|251.327|--dt|1e-3)
gs_cli_test(collide_under_resolved EXPECT_EXIT 0
            MATCH "warning: the contact spans only 7\\.9 steps of dt = 0\\.0002 s \\(fewer than 20\\)"
            COMMAND ${STUDY}|collide|--r1|1|--gamma-n|1000|--v|251.327|--integrator|verlet|--dt|2e-4)
gs_cli_test(collide_help_defaults EXPECT_EXIT 0 MATCH "--y-eff arg \\(=1e8\\)"
            NOMATCH "[0-9]\\.[0-9][0-9][0-9][0-9][0-9][0-9][0-9]" COMMAND ${STUDY}|collide|--help)
gs_cli_test(eta_help_defaults EXPECT_EXIT 0 MATCH "v\\* is the dimensionless damping"
            NOMATCH "[0-9]\\.[0-9][0-9][0-9][0-9][0-9][0-9][0-9]" COMMAND ${STUDY}|eta|--help)
gs_cli_test(bench_help_defaults EXPECT_EXIT 0 MATCH "--warm arg \\(=1\\)"
            NOMATCH "[0-9]\\.[0-9][0-9][0-9][0-9][0-9][0-9][0-9]" COMMAND ${STUDY}|bench|--help)
gs_cli_test(gsa_help_defaults EXPECT_EXIT 0 MATCH "--confidence arg \\(=0\\.95\\)"
            NOMATCH "[0-9]\\.[0-9][0-9][0-9][0-9][0-9][0-9][0-9]" COMMAND ${STUDY}|gsa|--help)
gs_cli_test(eta_scene EXPECT_EXIT 0
            MATCH "R = 0\\.6, 1, 1\\.4 cm, v = 251\\.327 cm/s.*verlet dt = 3e-05 s.*  1000  wall    1\\.4"
            COMMAND ${STUDY}|eta|--scene|scenes/paper.yaml|--no-engine)
gs_cli_test(eta_missing_scene EXPECT_EXIT 2 MATCH "nope\\.yaml"
            COMMAND ${STUDY}|eta|--scene|nope.yaml)

# study run: --set, paths from any folder (with the paths tried), --jobs on a scene, an --out of
# another scene refused, the scene text in shortest decimals.
gs_cli_test(run_missing_lists_paths EXPECT_EXIT 2
            MATCH "no_such_scene\\.yaml: no such file \\(tried no_such_scene\\.yaml, studies/no_such_scene\\.yaml, .*/studies/no_such_scene\\.yaml\\)"
            COMMAND ${STUDY}|run|no_such_scene.yaml)
gs_cli_test(run_from_any_folder_with_jobs EXPECT_EXIT 0 WORKDIR ${CMAKE_BINARY_DIR}
            MATCH "wrote .*fromdir/run\\.h5"
            COMMAND ${STUDY}|run|scenes/small.yaml|--out|${SCRATCH}/fromdir|--quiet|--jobs|2)
gs_cli_test(run_set EXPECT_EXIT 0 MATCH "wrote .*set/run\\.h5"
            COMMAND ${STUDY}|run|scenes/small.yaml|--set|material.gamma_n=500|--set|seed=3|--out|${SCRATCH}/set|--quiet)
gs_cli_test(run_set_unknown_key EXPECT_EXIT 2
            MATCH "--set 'material\\.gama_n=5': 'material\\.gama_n' is not a scene key \\(did you mean 'material\\.gamma_n'\\?\\)"
            COMMAND ${STUDY}|run|scenes/small.yaml|--set|material.gama_n=5|--out|${SCRATCH}/setbad)
gs_cli_test(run_set_bad_value EXPECT_EXIT 2
            MATCH "--set 'material\\.gamma_n=-5' \\(.*small\\.yaml\\): key 'material\\.gamma_n': expected a number >= 0, got '-5'"
            COMMAND ${STUDY}|run|scenes/small.yaml|--set|material.gamma_n=-5|--out|${SCRATCH}/setbad)
gs_cli_test(run_set_malformed EXPECT_EXIT 2 MATCH "--set 'gamma': expected KEY=VALUE"
            COMMAND ${STUDY}|run|scenes/small.yaml|--set|gamma|--out|${SCRATCH}/setbad)
gs_cli_test(run_set_on_sweep EXPECT_EXIT 2 MATCH "--set applies to a single scene"
            COMMAND ${STUDY}|run|sweeps/damping-small.yaml|--set|seed=1)
gs_cli_test(run_out_of_another_scene EXPECT_EXIT 2 DEPENDS cli.run_small
            MATCH "small/run\\.h5 holds a run of another scene: choose another --out"
            COMMAND ${STUDY}|run|scenes/small.yaml|--set|material.gamma_n=500|--out|${SCRATCH}/small|--quiet)
gs_cli_test(run_stale_failed_of_another_scene EXPECT_EXIT 2
            DEPENDS "cli.run_unstable;cli.unstable_leaves_no_result"
            MATCH "unstable/run\\.failed\\.h5 holds a run of another scene"
            COMMAND ${STUDY}|run|scenes/small.yaml|--out|${SCRATCH}/unstable|--quiet)
# The interrupted run says so (exit 130, run.failed.h5 kept); a later success of the same scene
# removes a stale failed file; scene text in shortest decimals and unit attributes in the run
# file; `study analyze` on a folder of scene runs (wall_flow.csv, warnings in transitions.json).
add_test(NAME cli.run_interrupt_and_stale
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interrupt.sh ${STUDY} ${SCRATCH}/interrupt)
set_tests_properties(cli.run_interrupt_and_stale PROPERTIES LABELS cli WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# study analyze on one run folder and on a folder of scene runs; wall flow; warnings on the
# terminal (fewer than three seeds; a kernel that fell back).
gs_cli_test(analyze_run_folder EXPECT_EXIT 0 DEPENDS cli.run_set
            MATCH "wall flow at gamma_n 500 +W = [-0-9.e]+ ± [0-9.e]+ cm/interval \\(1 seed\\).*warning: fewer than three seeds at gamma_n 500 \\(1\\)"
            COMMAND ${STUDY}|analyze|${SCRATCH}/set|--no-figures)
gs_cli_test(analyze_kernel_fallback_warns EXPECT_EXIT 0 DEPENDS cli.run_set
            MATCH "warning: run .*kernel requested, but the run has no particle frames.*binned field used"
            COMMAND ${STUDY}|analyze|${SCRATCH}/set|--no-figures|--quiet|--kernel|gaussian|--out|${SCRATCH}/set/kernel)
gs_cli_test(analyze_particles_run_fallback_warns EXPECT_EXIT 0 DEPENDS cli.run_set
            MATCH "warning: particles\\.run 'nope' not among the runs used \\(the particle picture shows"
            COMMAND ${STUDY}|analyze|${SCRATCH}/set|--no-figures|--quiet|--particles-run|nope|--out|${SCRATCH}/set/prun)
