# Study runner tests (label `study`): bad sweep files and command lines, the local and MPI
# executors (a worker rank SIGKILLed under mpirun --enable-recovery; a build without MPI under
# mpirun), caching, resume after SIGKILL, Ctrl-C, failure isolation and concurrent runners, on
# the tiny sweeps of tests/data/sweeps. The shell tests use check_runs to inspect run files.
set(STUDY $<TARGET_FILE:study>)
set(SWEEPS ${CMAKE_SOURCE_DIR}/tests/data/sweeps)
set(SCRATCH ${CMAKE_BINARY_DIR}/study-scratch)

add_executable(check_runs check_runs.cpp)
target_link_libraries(check_runs PRIVATE gs_study)
add_executable(check_transitions check_transitions.cpp)
target_link_libraries(check_transitions PRIVATE gs_analysis yaml-cpp)

# A command line: exit status and a regular expression on its output.
# NOTHING_IN: a folder (the test's own, emptied first) in which the command must write nothing.
function(gs_study_expect name)
  cmake_parse_arguments(T "" "EXPECT_EXIT;MATCH;NOTHING_IN" "COMMAND" ${ARGN})
  add_test(NAME study.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=${T_COMMAND} -DEXPECT_EXIT=${T_EXPECT_EXIT}
                   -DMATCH=${T_MATCH} -DWORKDIR=${CMAKE_SOURCE_DIR} -DCLEAN=${T_NOTHING_IN}
                   -DABSENT=${T_NOTHING_IN}
                   -P ${CMAKE_SOURCE_DIR}/tests/cli/expect.cmake)
  set_tests_properties(study.${name} PROPERTIES LABELS study)
endfunction()

# A shell test: tests/study/<name>.sh STUDY CHECK SOURCE_DIR SCRATCH/<name>.
function(gs_study_script name)
  add_test(NAME study.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${STUDY} $<TARGET_FILE:check_runs>
                   ${CMAKE_SOURCE_DIR} ${SCRATCH}/${name})
  set_tests_properties(study.${name} PROPERTIES LABELS study TIMEOUT 120)
endfunction()

gs_study_expect(run_help EXPECT_EXIT 0 MATCH "--shard.*--retry-failed.*--dry-run"
                COMMAND ${STUDY}|run|--help)
gs_study_expect(status_help EXPECT_EXIT 0 MATCH "index.csv" COMMAND ${STUDY}|status|--help)
# A sweep path is looked up under studies/ too; --dry-run writes nothing (its --out folder, removed
# first, does not exist afterwards: checked in the same test).
gs_study_expect(dry_run_damping EXPECT_EXIT 0
                MATCH "damping: 90 runs \\(30 points x 3 replicas\\).*\n0 +[0-9a-f]+ +[a-z]+ +0 +[0-9]+ +50\n.*\n89 +[0-9a-f]+ +[a-z]+ +2 +[0-9]+ +10000\n"
                NOTHING_IN ${SCRATCH}/never-written-damping
                COMMAND ${STUDY}|run|sweeps/damping.yaml|--dry-run|--out|${SCRATCH}/never-written-damping)
gs_study_expect(dry_run_small EXPECT_EXIT 0 MATCH "damping-small: 90 runs .* 90 to run \\(dry run: nothing written\\)"
                NOTHING_IN ${SCRATCH}/never-written-small
                COMMAND ${STUDY}|run|sweeps/damping-small.yaml|--dry-run|--out|${SCRATCH}/never-written-small)
gs_study_expect(bad_shard EXPECT_EXIT 2 MATCH "--shard: expected K/N with 0 <= K < N \\(e.g. 0/4\\), got '2/2'"
                COMMAND ${STUDY}|run|${SWEEPS}/tiny.yaml|--dry-run|--shard|2/2)
gs_study_expect(bad_jobs EXPECT_EXIT 2 MATCH "--jobs: expected an integer >= 1"
                COMMAND ${STUDY}|run|${SWEEPS}/tiny.yaml|--jobs|0)
gs_study_expect(bad_mpi_timeout EXPECT_EXIT 2 MATCH "--mpi-timeout: expected a number of seconds in \\[1, 86400\\]"
                COMMAND ${STUDY}|run|${SWEEPS}/tiny.yaml|--mpi-timeout|0.5)
gs_study_expect(scene_with_sweep_option EXPECT_EXIT 2 MATCH "--shard applies to sweeps; .*small.yaml is a scene"
                COMMAND ${STUDY}|run|scenes/small.yaml|--shard|0/2)
gs_study_expect(missing_sweep EXPECT_EXIT 2 MATCH "no_such_sweep.yaml"
                COMMAND ${STUDY}|run|sweeps/no_such_sweep.yaml)
gs_study_expect(status_missing EXPECT_EXIT 2 MATCH "no_such_folder: no such folder"
                COMMAND ${STUDY}|status|${SCRATCH}/no_such_folder)
gs_study_expect(status_not_results EXPECT_EXIT 2 MATCH "no index.csv here or in its subfolders"
                COMMAND ${STUDY}|status|${CMAKE_SOURCE_DIR}/tests/data)

# Bad sweep files: each a specific message with file and line (point 9 of the issue), and no
# output folder written. Each
# entry is "<file stem> <regular expression>" (no semicolons: they would split the command).
set(B ${SWEEPS}/bad)
foreach(case
    "unknown_key unknown_key.yaml:5: unknown key 'replica'. accepted keys at the top level: name, scene, seed"
    "not_scene_key not_scene_key.yaml:6: axis 'material.gama_n': not a scene key \\(did you mean 'material.gamma_n'\\?\\)"
    "map_key map_key.yaml:6: axis 'material': expected a scene key naming one value, got the map 'material'"
    "empty_values empty_values.yaml:6: axis 'material.gamma_n': expected a non-empty sequence of values, got an empty sequence"
    "empty_vary empty_vary.yaml:5: key 'vary': expected a map of dotted scene keys to axes .*got an empty map"
    "bad_linspace bad_linspace.yaml:6: axis 'material.gamma_n' linspace: expected \\[first, last, count\\], got a sequence of 2"
    "bad_logspace bad_logspace.yaml:6: axis 'material.gamma_n' logspace: expected endpoints > 0, got 0 and 1000"
    "bad_count bad_count.yaml:6: axis 'material.gamma_n' linspace count: expected an integer in \\[1, 1000000\\], got '2.5'"
    "unknown_form unknown_form.yaml:6: axis 'material.gamma_n': unknown form 'range'. expected values"
    "zip_unequal zip_unequal.yaml:6: zip group 1: expected axes of equal length, got 'material.gamma_n' with 3 values and 'material.mu' with 2"
    "replicas_zero replicas_zero.yaml:5: key 'replicas': expected an integer in \\[1, 1000000\\], got '0'"
    "replicas_fraction replicas_fraction.yaml:5: key 'replicas': expected an integer in \\[1, 1000000\\], got '1.5'"
    "missing_scene missing_scene.yaml:3: key 'scene': cannot read scene file '.*no_such_scene.yaml': No such file or directory"
    "scene_is_dir scene_is_dir.yaml:3: key 'scene': cannot read scene file '.*': it is a directory"
    "bad_base_scene bad_gamma.yaml:[0-9]+: key 'material.gamma_n': expected a number >= 0"
    "bad_value bad_value.yaml:6: axis 'material.gamma_n' value '-3': .*tiny_scene.yaml:[0-9]+: key 'material.gamma_n': expected a number >= 0, got '-3'"
    "duplicate_axis duplicate_axis.yaml:8: axis 'material.gamma_n' given twice \\(first on line 6\\)"
    "duplicate_runs duplicate_runs.yaml:6: axis 'material.gamma_n': the values '1000' and '1e3' give the same run"
    "seed_axis seed_axis.yaml:6: axis 'seed': the seed is not set or varied directly. use 'replicas'"
    "syntax syntax.yaml:[0-9]+: YAML syntax error"
    "missing_seed missing_seed.yaml:1: missing required key 'seed'"
    "bad_name bad_name.yaml:2: key 'name': expected a name of letters, digits")
  string(REGEX REPLACE " .*" "" name "${case}")
  string(REGEX REPLACE "^[^ ]+ " "" match "${case}")
  gs_study_expect(bad_${name} EXPECT_EXIT 2 MATCH "${match}" NOTHING_IN ${SCRATCH}/bad-${name}
                  COMMAND ${STUDY}|run|${B}/${name}.yaml|--out|${SCRATCH}/bad-${name})
endforeach()

gs_study_script(local_cache)
gs_study_script(failure)
gs_study_script(kill_resume)
gs_study_script(checkpoint_resume)
gs_study_script(disk_full)
gs_study_script(bad_paths)
gs_study_script(interrupt)
gs_study_script(concurrent)
gs_study_script(stability)
gs_study_script(gsa_study)
gs_study_script(refine)
gs_study_script(calibrate)
gs_study_script(phase_map)
if(MPI_C_FOUND)
  # The study command as a build without MPI has it: linked with the no-MPI variant of
  # study/exec/mpi.cpp, the only source GS_HAVE_MPI changes (it is private to gs_study, so this
  # copy compiles without it and the library's MPI variant is not linked in). Built with
  # check_runs, which every study test needs.
  add_executable(study_nompi ${CMAKE_SOURCE_DIR}/study/cli/main.cpp
                             ${CMAKE_SOURCE_DIR}/study/cli/responses.cpp
                             ${CMAKE_SOURCE_DIR}/study/cli/calibrate.cpp
                             ${CMAKE_SOURCE_DIR}/study/exec/mpi.cpp)
  target_link_libraries(study_nompi PRIVATE gs_study gs_analysis)
  add_dependencies(check_runs study_nompi)
  find_program(GS_MPIRUN NAMES mpirun mpiexec)
  if(GS_MPIRUN)
    gs_study_script(mpi)
    gs_study_script(mpi_kill)
    gs_study_script(mpi_checkpoint)
    gs_study_script(mpi_refine)
    gs_study_script(mpi_calibrate)
    gs_study_script(nompi)
  endif()
endif()

# The transition check (label `transitions`, issue 6): the CI sweep, its analysis and the bands
# of ci_transitions.yaml; a few minutes on two cores.
add_test(NAME transitions.ci
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci_transitions.sh ${STUDY}
                 $<TARGET_FILE:check_transitions> ${CMAKE_SOURCE_DIR} ${SCRATCH}/ci_transitions)
set_tests_properties(transitions.ci PROPERTIES LABELS transitions TIMEOUT 1500 COST 10000)

# The wall-flow and gamma_1 check (label `transitions`, issue 13 part 5): the wall-flow reversal
# and the topology's gamma_1 of the CI system in a 44 cm box (48 runs of 300 cycles, as its reference with other seeds) located
# inside the bands of ci_wall_flow.yaml; about two minutes on two cores.
add_test(NAME transitions.ci_wall_flow
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci_wall_flow.sh ${STUDY}
                 $<TARGET_FILE:check_transitions> ${CMAKE_SOURCE_DIR} ${SCRATCH}/ci_wall_flow)
set_tests_properties(transitions.ci_wall_flow PROPERTIES LABELS transitions TIMEOUT 900 COST 9000)
