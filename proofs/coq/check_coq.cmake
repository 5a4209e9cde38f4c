# cmake -DSRC=proofs/coq/<set> -DWORK=<build dir> -DCOQ_MAKEFILE=... -DMAKE=... -P check_coq.cmake
# Copies the committed development (so no .vo lands in the source tree) and checks it. With
# -DASSUMPTIONS_FILE=All.v (a per-set development): no source may assume anything (Admitted,
# Axiom, ...), and every `Print Assumptions` of that file may list only the axioms of Coq's
# reals and the kernel's primitive integers and floats (assumptions.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/assumptions.cmake)
if(DEFINED ASSUMPTIONS_FILE)
  file(GLOB _sources ${SRC}/*.v)
  refuse_admitted(${_sources})
endif()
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
execute_process(COMMAND ${MAKE} -f CoqMakefile -j2 WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc
                OUTPUT_VARIABLE _make_out ERROR_VARIABLE _make_err)
message("${_make_out}${_make_err}")
string(TIMESTAMP _t1 "%s")
math(EXPR _dt "${_t1} - ${_t0}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SRC}: a proof does not check (coqc failed, see above)")
endif()
message(STATUS "${SRC}: all proofs check (${_dt} s wall)")
if(DEFINED ASSUMPTIONS_FILE)
  # The file that prints the assumptions depends on every other, so make compiled it last and
  # alone: its Print Assumptions output is the tail of make's output.
  file(STRINGS ${SRC}/${ASSUMPTIONS_FILE} _prints REGEX "^Print Assumptions ")
  list(LENGTH _prints _nprints)
  check_assumptions("${_make_out}" ${_nprints}
                    "${SKATEPROOF_COQ_REALS_AXIOMS}|${SKATEPROOF_COQ_PRIMITIVES}")
endif()
