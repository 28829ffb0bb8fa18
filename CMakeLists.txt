cmake_minimum_required(VERSION 3.25)
project(grainshake VERSION 0.1.0 LANGUAGES C CXX)

# Model version: bump whenever a change alters the numbers a scene produces. It enters every
# run id (study/), so cached runs of an older model are never reused.
set(GS_MODEL_VERSION 1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GS_BUILD_TESTS "Build the Catch2 test suite" ON)
option(GS_BUILD_BENCH "Build the Google Benchmark target (never part of ctest)" ON)
option(GS_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(GS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; .ci/fuzz)" OFF)

add_compile_options(-Wall -Wextra)
if(GS_SANITIZE)
  # -Wno-maybe-uninitialized: under the sanitizers at -O1, GCC 12's maybe-uninitialized analysis
  # reports false positives inside libstdc++'s <regex> (std::function members of its automaton);
  # the Release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GS_NATIVE)
  add_compile_options(-march=native)
endif()
if(GS_FUZZ)
  # Every object instrumented for libFuzzer's coverage and the sanitizers; only the fuzz
  # targets link the fuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
# OpenTURNS (Debian libopenturns-dev): the emulators of analysis/emulate and the reference Sobol
# estimators of the gsa unit tests.
find_package(OpenTURNS 1.20 REQUIRED)

# Build provenance baked into the binary (git revision when built from a checkout).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GS_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GS_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GS_GIT_REV)
  set(GS_GIT_REV "unknown")
elseif(GS_GIT_DIRTY)
  set(GS_GIT_REV "${GS_GIT_REV}-dirty")
endif()
configure_file(engine/core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/engine/core/version.hpp @ONLY)

# --- theory: exact two-body collision (GSL), Pade, the paper's eta formula -------------------
# The lowest layer: includes nothing of the project's other folders.
file(GLOB GS_THEORY_SOURCES CONFIGURE_DEPENDS theory/*.cpp)
add_library(gs_theory STATIC ${GS_THEORY_SOURCES})
target_include_directories(gs_theory PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(gs_theory PUBLIC GSL::gsl)

# --- engine: one run of one scene ------------------------------------------------------------
# Includes theory/ (dt: auto, the stability guard); never analysis/ or study/.
# The scene reader (engine/scene, engine/text: YAML, schema, canonical text) is a library of its
# own, gs_scene, which gs_engine links: the sweep reader and the fuzz targets (tests/fuzz) use it
# without the contact-law units. Both carry the same compile options.
file(GLOB GS_SCENE_SOURCES CONFIGURE_DEPENDS engine/scene/*.cpp engine/text/*.cpp)
add_library(gs_scene STATIC ${GS_SCENE_SOURCES})
target_include_directories(gs_scene PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(gs_scene PUBLIC yaml-cpp)
file(GLOB GS_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*/*.cpp)
list(FILTER GS_ENGINE_SOURCES EXCLUDE REGEX ".*/engine/(scene|text)/[^/]*\\.cpp$")
add_library(gs_engine STATIC ${GS_ENGINE_SOURCES})
target_include_directories(gs_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated
                                            ${HDF5_INCLUDE_DIRS})
target_link_libraries(gs_engine PUBLIC gs_scene gs_theory Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES})
target_compile_definitions(gs_engine PUBLIC ${HDF5_DEFINITIONS})
# The engine never reads errno: without it, sqrt is one instruction (no call for negative
# arguments) and loops with sqrt vectorise. Values are unchanged (sqrt is correctly rounded).
# Without GS_NATIVE, no contraction into fused multiply-adds: the AVX2/AVX-512 clones of the
# hot loops (engine/core/simd.hpp) then give the same bits as the baseline x86-64 code.
target_compile_options(gs_scene PUBLIC -fno-math-errno $<$<NOT:$<BOOL:${GS_NATIVE}>>:-ffp-contract=off>)
# GS_SIMD_ISA: pin the hot loops to one clone (avx512f, avx2 or default) instead of picking one
# at load time; only for comparing the clones' bits (tests/golden/simd_clones.sh).
set(GS_SIMD_ISA "" CACHE STRING "Compile only this clone of the hot loops: avx512f, avx2, default")
if(GS_SIMD_ISA)
  if(NOT GS_SIMD_ISA MATCHES "^(avx512f|avx2|default)$")
    message(FATAL_ERROR "GS_SIMD_ISA: expected avx512f, avx2 or default, got '${GS_SIMD_ISA}'")
  endif()
  target_compile_definitions(gs_engine PUBLIC GS_SIMD_ISA_${GS_SIMD_ISA})
endif()

# --- analysis: run files -> profiles, transitions, eta, figures -------------------------------
# Reads run files and scenes (engine/io, engine/scene) and asks the engine for facts of a
# scene: the resolved time step and damping rate (engine/run/setup.hpp) and the one-collision
# probe (engine/run/probes.hpp); compares them with theory/. Never includes study/.
file(GLOB GS_ANALYSIS_SOURCES CONFIGURE_DEPENDS analysis/*/*.cpp)
add_library(gs_analysis STATIC ${GS_ANALYSIS_SOURCES})
target_include_directories(gs_analysis PUBLIC ${CMAKE_SOURCE_DIR})
# OpenTURNS (found above) also serves the Gaussian-process emulators of analysis/emulate
# (KrigingAlgorithm); its headers are included only in analysis/emulate/emulator.cpp.
target_link_libraries(gs_analysis PUBLIC gs_engine gs_theory Boost::program_options)
target_link_libraries(gs_analysis PRIVATE OT)

# --- study: sweeps, executors and the command-line front end (bin: build/study) --------------
find_package(MPI COMPONENTS C)
file(GLOB GS_STUDY_SOURCES CONFIGURE_DEPENDS study/*/*.cpp)
# main.cpp, responses.cpp (the refinement responses) and calibrate.cpp (the calibration's waves),
# which use the analysis, belong to the binary.
list(FILTER GS_STUDY_SOURCES EXCLUDE REGEX ".*/study/cli/(main|responses|calibrate)\\.cpp$")
add_library(gs_study STATIC ${GS_STUDY_SOURCES})
target_include_directories(gs_study PUBLIC ${CMAKE_SOURCE_DIR})
# The library runs scenes and sweeps (engine only); the front end adds the analysis commands.
target_link_libraries(gs_study PUBLIC gs_engine gs_theory Boost::program_options)
if(MPI_C_FOUND)
  target_link_libraries(gs_study PUBLIC MPI::MPI_C)
  # Only study/exec/mpi.cpp looks at it (tests/study links the no-MPI variant of that file).
  target_compile_definitions(gs_study PRIVATE GS_HAVE_MPI=1)
  # The MPI executor's protocol, master and worker (study/exec/mpi/): built only with MPI.
  file(GLOB GS_STUDY_MPI_SOURCES CONFIGURE_DEPENDS study/exec/mpi/*.cpp)
  target_sources(gs_study PRIVATE ${GS_STUDY_MPI_SOURCES})
endif()

add_executable(study study/cli/main.cpp study/cli/responses.cpp study/cli/calibrate.cpp)
target_link_libraries(study PRIVATE gs_study gs_analysis)
# The repository root, for scene and sweep paths given relative to studies/ from any folder.
target_compile_definitions(study PRIVATE GS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(GS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # tests/unit/gsa/test_openturns.cpp: the Sobol estimators against OpenTURNS's.
  target_link_libraries(gs_unit_tests PRIVATE OT)
endif()
if(GS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(GS_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(tests/bench)
  endif()
endif()
