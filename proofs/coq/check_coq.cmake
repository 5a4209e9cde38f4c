# cmake -DSRC=proofs/coq/<set> -DWORK=<build dir> -DCOQ_MAKEFILE=... -DMAKE=... -P check_coq.cmake
# Copies the committed development (so no .vo lands in the source tree) and checks it.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(GLOB _files ${SRC}/*.v ${SRC}/_CoqProject)
file(COPY ${_files} DESTINATION ${WORK})
execute_process(COMMAND ${COQ_MAKEFILE} -f _CoqProject -o CoqMakefile
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "coq_makefile failed in ${WORK}")
endif()
string(TIMESTAMP _t0 "%s")
execute_process(COMMAND ${MAKE} -f CoqMakefile -j2 WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc)
string(TIMESTAMP _t1 "%s")
math(EXPR _dt "${_t1} - ${_t0}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SRC}: a proof does not check (coqc failed, see above)")
endif()
message(STATUS "${SRC}: all proofs check (${_dt} s wall)")
