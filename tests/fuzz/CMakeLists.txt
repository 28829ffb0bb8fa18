# libFuzzer targets (docs/validation.md#fuzzing), built only with -DGS_FUZZ=ON and clang by
# .ci/fuzz, which builds these targets alone. Each compiles just the sources its reader needs:
# the scene reader is the library gs_scene; the others list their few sources here instead of
# linking gs_engine or gs_analysis, whose contact-law units take minutes to build with the
# sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
set(SRC ${CMAKE_SOURCE_DIR})

function(gs_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp ${F_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${SRC} ${CMAKE_BINARY_DIR}/generated
                                                  ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(fuzz_${name} PRIVATE GS_SOURCE_DIR="${SRC}" ${HDF5_DEFINITIONS})
  target_link_libraries(fuzz_${name} PRIVATE gs_scene ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

gs_fuzz_target(scene)
file(GLOB GS_FUZZ_SWEEP_SOURCES CONFIGURE_DEPENDS ${SRC}/study/sweep/*.cpp ${SRC}/study/design/*.cpp)
gs_fuzz_target(sweep SOURCES ${GS_FUZZ_SWEEP_SOURCES} LIBS GSL::gsl)
# The run-file readers and the analysis front end they share with the options (the response
# names of analysis/gsa), as one static library: each target links only the objects it uses.
# The list is what the two targets' link maps pull in (no theory, no contact laws).
file(GLOB GS_FUZZ_ANALYSIS_SOURCES CONFIGURE_DEPENDS
     ${SRC}/analysis/view/*.cpp ${SRC}/analysis/fields/*.cpp ${SRC}/analysis/gsa/*.cpp
     ${SRC}/analysis/profiles/*.cpp ${SRC}/analysis/flow/*.cpp ${SRC}/analysis/output/*.cpp
     ${SRC}/analysis/options/*.cpp ${SRC}/analysis/run/*.cpp)
add_library(gs_fuzz_analysis STATIC ${GS_FUZZ_ANALYSIS_SOURCES}
            ${SRC}/analysis/accuracy/common.cpp ${SRC}/analysis/plot/gnuplot.cpp
            ${SRC}/analysis/cli/options.cpp ${SRC}/engine/io/h5file.cpp
            ${SRC}/engine/io/xdmf.cpp)
target_include_directories(gs_fuzz_analysis PUBLIC ${SRC} ${CMAKE_BINARY_DIR}/generated
                                                   ${HDF5_INCLUDE_DIRS})
target_compile_definitions(gs_fuzz_analysis PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(gs_fuzz_analysis PUBLIC gs_scene Eigen3::Eigen GSL::gsl ${HDF5_C_LIBRARIES})
gs_fuzz_target(options LIBS gs_fuzz_analysis)
gs_fuzz_target(runfile LIBS gs_fuzz_analysis)
# study gsa's two CSV tables: analysis/gsa (tables, estimators) from the same library.
gs_fuzz_target(gsa_csv LIBS gs_fuzz_analysis)
# The checkpoint reader: engine/io/checkpoint.cpp alone (it needs only engine/core/errors.hpp).
gs_fuzz_target(checkpoint SOURCES ${SRC}/engine/io/checkpoint.cpp)
