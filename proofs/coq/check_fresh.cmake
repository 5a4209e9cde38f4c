# cmake -DEXE=skateproof -DPARAMS=data/params/<set>.toml -DCOMMITTED=proofs/coq/<set> -DOUT=<dir>
#       -P check_fresh.cmake
# Regenerates the development and fails when any file differs from the committed one.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${EXE} export-coq ${PARAMS} --out ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "skateproof export-coq ${PARAMS} failed (exit ${rc})")
endif()
file(GLOB _new RELATIVE ${OUT} ${OUT}/*)
file(GLOB _old RELATIVE ${COMMITTED} ${COMMITTED}/*.v ${COMMITTED}/_CoqProject ${COMMITTED}/README.md)
list(SORT _new)
list(SORT _old)
if(NOT "${_new}" STREQUAL "${_old}")
  message(FATAL_ERROR "${COMMITTED} is stale: files ${_old}, regenerated ${_new}")
endif()
foreach(f ${_new})
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${f} ${COMMITTED}/${f}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${COMMITTED}/${f} is stale (differs from `skateproof export-coq ${PARAMS}`);"
                        " regenerate it with that command and commit it")
  endif()
endforeach()
message(STATUS "${COMMITTED} is up to date with ${PARAMS}")
