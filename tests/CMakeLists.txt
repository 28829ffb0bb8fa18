find_package(Catch2 2 REQUIRED)
include(Catch)

# Unit tests: parts against hand values, YAML errors, neighbour lists against brute force, I/O.
file(GLOB_RECURSE GS_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
add_executable(gs_unit_tests main.cpp ${GS_UNIT_TESTS})
target_link_libraries(gs_unit_tests PRIVATE gs_study Catch2::Catch2)
target_compile_definitions(gs_unit_tests PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 GS_BINARY_DIR="${CMAKE_BINARY_DIR}")
catch_discover_tests(gs_unit_tests PROPERTIES LABELS unit)

# Physics tests: the engine against theory (restitution, contact time, balances, convergence).
file(GLOB_RECURSE GS_PHYSICS_TESTS CONFIGURE_DEPENDS physics/*.cpp)
add_executable(gs_physics_tests main.cpp ${GS_PHYSICS_TESTS})
target_link_libraries(gs_physics_tests PRIVATE gs_study Catch2::Catch2)
target_compile_definitions(gs_physics_tests PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                    GS_BINARY_DIR="${CMAKE_BINARY_DIR}")
catch_discover_tests(gs_physics_tests PROPERTIES LABELS physics)

add_subdirectory(cli)
# The study runner's tests (sweeps, executors, MPI) live in their own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/study/CMakeLists.txt)
  add_subdirectory(study)
endif()
