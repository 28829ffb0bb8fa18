# Command-line tests of build/study (engine commands): exit codes, JSON output, guard stops.
set(STUDY $<TARGET_FILE:study>)
set(DATA ${CMAKE_SOURCE_DIR}/tests/data)
set(SCRATCH ${CMAKE_BINARY_DIR}/cli-scratch)

# A command line: exit status and a regular expression on its output. SCRATCH: the test's own
# folder under cli-scratch, emptied before the command runs; POST: a check run afterwards on it
# (as DIR).
function(gs_cli_test name)
  cmake_parse_arguments(T "" "EXPECT_EXIT;MATCH;SCRATCH;POST" "COMMAND" ${ARGN})
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=${T_COMMAND} -DEXPECT_EXIT=${T_EXPECT_EXIT}
                   -DMATCH=${T_MATCH} -DWORKDIR=${CMAKE_SOURCE_DIR} -DCLEAN=${T_SCRATCH}
                   -DDIR=${T_SCRATCH} -DPOST=${T_POST}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

gs_cli_test(help EXPECT_EXIT 0 MATCH "commands:" COMMAND ${STUDY}|--help)
gs_cli_test(no_args EXPECT_EXIT 2 MATCH "usage" COMMAND ${STUDY})
gs_cli_test(unknown_command EXPECT_EXIT 2 MATCH "unknown command" COMMAND ${STUDY}|frobnicate)
gs_cli_test(run_help EXPECT_EXIT 0 MATCH "--out" COMMAND ${STUDY}|run|--help)
gs_cli_test(bench_help EXPECT_EXIT 0 MATCH "--steps" COMMAND ${STUDY}|bench|--help)
gs_cli_test(collide_help EXPECT_EXIT 0 MATCH "--gamma-n" COMMAND ${STUDY}|collide|--help)
gs_cli_test(collide_missing EXPECT_EXIT 2 MATCH "required" COMMAND ${STUDY}|collide|--r1|1)
gs_cli_test(collide_json EXPECT_EXIT 0 MATCH "\"eps\": 0\\.97[0-9]*, \"contact_time\": 0\\.00211"
            COMMAND ${STUDY}|collide|--r1|1|--r2|1|--gamma-n|1000|--v|251.327|--wall|--json)
gs_cli_test(collide_bad_integrator EXPECT_EXIT 2 MATCH "gear6 or verlet"
            COMMAND ${STUDY}|collide|--r1|1|--r2|1|--gamma-n|1000|--v|100|--integrator|rk4)
gs_cli_test(run_missing_file EXPECT_EXIT 2 MATCH "no_such_scene.yaml"
            COMMAND ${STUDY}|run|no_such_scene.yaml)
gs_cli_test(run_bad_scene EXPECT_EXIT 2 MATCH "bad_gamma.yaml:[0-9]+: key 'material.gamma_n'"
            COMMAND ${STUDY}|run|${DATA}/bad/bad_gamma.yaml)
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
