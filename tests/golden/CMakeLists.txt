# Golden runs (label `golden`; docs/validation.md "Golden runs"): the digests of the 60 short runs (30 laws x 2 integrators),
# each contact law with each integrator, against tests/data/golden/digests.txt.
add_executable(run_digest run_digest.cpp)
target_link_libraries(run_digest PRIVATE gs_study)
# The digests pin the bits of the portable build: -march=native contracts into fused
# multiply-adds (other bits, by design: docs/performance.md), so it has no golden test.
if(NOT GS_NATIVE)
  add_test(NAME golden.runs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh $<TARGET_FILE:study>
                   $<TARGET_FILE:run_digest> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/golden-scratch/runs)
  set_tests_properties(golden.runs PROPERTIES LABELS golden TIMEOUT 300)
endif()
