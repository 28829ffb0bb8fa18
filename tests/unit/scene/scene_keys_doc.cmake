# The scene-key table of docs/scene-file.md against the schema: the block between the
# scene-keys marker lines must equal `study scene-keys --markdown`.
#   check:       cmake -DSTUDY=build/study -DDOC=docs/scene-file.md -P tests/unit/scene/scene_keys_doc.cmake
#   regenerate:  the same with -DUPDATE=1 (rewrites the block in place)
set(BEGIN_MARK "<!-- scene-keys:begin -->")
set(END_MARK "<!-- scene-keys:end -->")
execute_process(COMMAND ${STUDY} scene-keys --markdown OUTPUT_VARIABLE table RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${STUDY} scene-keys --markdown failed (exit ${rc})")
endif()
file(READ ${DOC} doc)
string(FIND "${doc}" "${BEGIN_MARK}\n" b)
string(FIND "${doc}" "${END_MARK}" e)
if(b EQUAL -1 OR e EQUAL -1 OR e LESS b)
  message(FATAL_ERROR "${DOC}: no '${BEGIN_MARK}' line followed by a '${END_MARK}' line")
endif()
string(LENGTH "${BEGIN_MARK}\n" blen)
math(EXPR start "${b} + ${blen}")
math(EXPR len "${e} - ${start}")
string(SUBSTRING "${doc}" ${start} ${len} block)
if(block STREQUAL table)
  return()
endif()
if(UPDATE)
  string(SUBSTRING "${doc}" 0 ${start} head)
  string(SUBSTRING "${doc}" ${e} -1 tail)
  file(WRITE ${DOC} "${head}${table}${tail}")
  message(STATUS "${DOC}: scene-key table regenerated")
  return()
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/scene-keys.expected.md "${table}")
message(FATAL_ERROR
  "${DOC}: the scene-key table differs from the schema (engine/scene/scene_schema.cpp); "
  "the expected block is in ${CMAKE_CURRENT_BINARY_DIR}/scene-keys.expected.md. Regenerate it with\n"
  "  cmake -DSTUDY=build/study -DDOC=docs/scene-file.md -DUPDATE=1 -P tests/unit/scene/scene_keys_doc.cmake\n"
  "(or paste the output of 'build/study scene-keys --markdown' between the marker lines).")
