# Runs CMD (a |-separated argument list) in WORKDIR; checks its exit code and that its combined
# output matches the regular expression MATCH. Optional: NOMATCH, a regular expression the output
# must not match; CLEAN, |-separated folders removed before
# the command (the test's own scratch: nothing an earlier run left can make it pass); ABSENT,
# |-separated paths that must not exist afterwards (a command that must write nothing); POST, a
# CMake script included afterwards (it sees the same variables, e.g. DIR).
if(CLEAN)
  string(REPLACE "|" ";" clean "${CLEAN}")
  file(REMOVE_RECURSE ${clean})
endif()
string(REPLACE "|" ";" args "${CMD}")
execute_process(COMMAND ${args} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_EXIT}\n--- output ---\n${all}")
endif()
if(MATCH AND NOT all MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}'\n--- output ---\n${all}")
endif()
if(NOMATCH AND all MATCHES "${NOMATCH}")
  message(FATAL_ERROR "output matches '${NOMATCH}', which it must not\n--- output ---\n${all}")
endif()
if(ABSENT)
  string(REPLACE "|" ";" absent "${ABSENT}")
  foreach(p ${absent})
    if(EXISTS ${p})
      message(FATAL_ERROR "${p} exists: the command was expected to write nothing there\n--- output ---\n${all}")
    endif()
  endforeach()
endif()
if(POST)
  include(${POST})
endif()
message(STATUS "ok: exit ${rc}\n${all}")
