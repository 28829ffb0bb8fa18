# Bad sweep inputs (issue 27, §3-§5): each refused with exit 2 and a message naming the file,
# the line, the key and the real cause (tests/data/bad/sweep_*.yaml); the design's CSV written
# whole or not at all. Included by tests/cli/CMakeLists.txt (gs_cli_test, STUDY, DATA, SCRATCH).
gs_cli_test(sweep_is_directory EXPECT_EXIT 2
            MATCH "tests/data/bad: is a directory, expected a scene or sweep file"
            NOMATCH "no such file" COMMAND ${STUDY}|run|${DATA}/bad|--dry-run)
gs_cli_test(design_is_directory EXPECT_EXIT 2 MATCH "tests/data/bad: is a directory"
            COMMAND ${STUDY}|design|${DATA}/bad)
gs_cli_test(sweep_nested_too_deep EXPECT_EXIT 2
            MATCH "sweep_deep.yaml:[0-9]+: YAML nested too deep: more than 498 levels of maps and sequences"
            NOMATCH "bad file" COMMAND ${STUDY}|design|${DATA}/bad/sweep_deep.yaml)
gs_cli_test(sweep_scene_is_sweep EXPECT_EXIT 2
            MATCH "sweep_scene_is_sweep.yaml:3: key 'scene': '.*tiny.yaml' is a sweep file"
            NOMATCH "did you mean" COMMAND ${STUDY}|design|${DATA}/bad/sweep_scene_is_sweep.yaml)
gs_cli_test(sweep_sample_duplicate EXPECT_EXIT 2
            MATCH "sweep_sample_duplicate.yaml:10: sample: duplicate key 'count' \\(first given on line 7\\)"
            COMMAND ${STUDY}|design|${DATA}/bad/sweep_sample_duplicate.yaml)
gs_cli_test(sweep_count_zero EXPECT_EXIT 2
            MATCH "sweep_count_zero.yaml:7: sample key 'count': expected an integer in \\[1, 1000000\\], got '0'"
            COMMAND ${STUDY}|design|${DATA}/bad/sweep_count_zero.yaml)
gs_cli_test(sweep_too_many_rows EXPECT_EXIT 2
            MATCH "sweep_too_many_rows.yaml:5: the sweep has 1e\\+12 design rows .*more than the limit of 1000000 rows"
            NOMATCH "bad_alloc" COMMAND ${STUDY}|run|${DATA}/bad/sweep_too_many_rows.yaml|--dry-run)
gs_cli_test(sweep_max_runs EXPECT_EXIT 2
            MATCH "sweep_max_runs.yaml:11: refine key 'max_runs': .*<= 1000000 \\(the limit on a sweep's runs\\), got '1e9'"
            COMMAND ${STUDY}|run|${DATA}/bad/sweep_max_runs.yaml|--dry-run)
gs_cli_test(sweep_width EXPECT_EXIT 2
            MATCH "sweep_width.yaml:10: refine key 'width': expected a number >= 4e-11 \\(in ln of 'material.gamma_n'\\), the narrowest bracket"
            NOMATCH "converged" COMMAND ${STUDY}|run|${DATA}/bad/sweep_width.yaml|--dry-run)
gs_cli_test(sweep_choice_many EXPECT_EXIT 2
            MATCH "sweep_choice_many.yaml:9: sample factor 'grains.count' choice: expected at most 1000 values"
            COMMAND ${STUDY}|design|${DATA}/bad/sweep_choice_many.yaml)
gs_cli_test(design_write_fails EXPECT_EXIT 0 MATCH "design writes: all or nothing"
            COMMAND bash|${CMAKE_CURRENT_SOURCE_DIR}/design_write.sh|${STUDY}|${CMAKE_SOURCE_DIR}/studies/sweeps/damping.yaml|${SCRATCH}/design_write)
