# Runs CMD (a |-separated argument list) in WORKDIR; checks its exit code, that its combined
# output matches the regular expression MATCH and (if given) does not match NOMATCH.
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
message(STATUS "ok: exit ${rc}\n${all}")
