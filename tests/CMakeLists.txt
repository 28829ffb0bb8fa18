find_package(Catch2 2 REQUIRED)
include(Catch)

# GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s <regex> (std::function in
# _State), which Catch2's main instantiates, when optimising with the sanitizers on. It is in the
# system headers' code, not ours: silence it for that one file only.
if(GS_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

# Unit tests: parts against hand values, YAML errors, neighbour lists against brute force, I/O.
file(GLOB_RECURSE GS_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
add_executable(gs_unit_tests main.cpp ${GS_UNIT_TESTS})
target_link_libraries(gs_unit_tests PRIVATE gs_study gs_analysis Catch2::Catch2)
target_compile_definitions(gs_unit_tests PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 GS_BINARY_DIR="${CMAKE_BINARY_DIR}")
catch_discover_tests(gs_unit_tests PROPERTIES LABELS unit)

# Physics tests: the engine against theory (restitution, contact time, balances, convergence).
file(GLOB_RECURSE GS_PHYSICS_TESTS CONFIGURE_DEPENDS physics/*.cpp)
add_executable(gs_physics_tests main.cpp ${GS_PHYSICS_TESTS})
target_link_libraries(gs_physics_tests PRIVATE gs_study gs_analysis Catch2::Catch2)
target_compile_definitions(gs_physics_tests PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                    GS_BINARY_DIR="${CMAKE_BINARY_DIR}")
catch_discover_tests(gs_physics_tests PROPERTIES LABELS physics)
# Test names that would break the discovered list above (';', unbalanced '[').
add_test(NAME unit.test_names COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.sh
                                      ${CMAKE_SOURCE_DIR})
set_tests_properties(unit.test_names PROPERTIES LABELS unit)
# The import graph from the #include lines: theory/, engine/, analysis/ never include upward.
add_test(NAME unit.layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(unit.layers PROPERTIES LABELS unit)

# The scene-key table of docs/scene-file.md is the schema's (study scene-keys --markdown).
add_test(NAME unit.scene_keys_doc
         COMMAND ${CMAKE_COMMAND} -DSTUDY=$<TARGET_FILE:study>
                 -DDOC=${CMAKE_SOURCE_DIR}/docs/scene-file.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/unit/scene/scene_keys_doc.cmake)
set_tests_properties(unit.scene_keys_doc PROPERTIES LABELS unit)

# The topology classifier's power study on real runs (tests/bench/classifier_power.sh); not a test.
add_executable(classifier_power bench/classifier_power.cpp)
target_link_libraries(classifier_power PRIVATE gs_analysis)

add_subdirectory(cli)
# ParaView, ASE and LAMMPS on the run's outputs (label clients; docs/viewing.md).
add_subdirectory(clients)
add_subdirectory(golden)
# The study runner's tests (sweeps, executors, MPI) live in their own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/study/CMakeLists.txt)
  add_subdirectory(study)
endif()
