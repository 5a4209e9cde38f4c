# cmake -DMODE=check|assumptions -DTHEOREMS=proofs/theorems -DDEFS=proofs/coq/paper-section5
#       -DWORK=<build dir> -DCOQ_MAKEFILE=... -DMAKE=<GNU make> -P check_theorems.cmake
#
# MODE=check: refuses Admitted/Axiom/... in the sources, copies the shared definitions
#   (Skateproof.v of paper-section5, the paper's (35)-(37), (18)-(19)) into WORK/coq/paper-section5
#   and checks proofs/theorems in WORK/theorems with ../coq/check_coq.cmake (coq_makefile, coqc),
#   so no .vo lands in the source tree and _CoqProject's -Q ../coq/paper-section5 resolves.
# MODE=assumptions: re-runs Assumptions.v in the checked copy and fails unless every
#   `Print Assumptions` lists only the axioms of Coq's classical reals below (an Admitted
#   lemma or a user Axiom/Parameter would be listed by name, and fail).
include(${CMAKE_CURRENT_LIST_DIR}/../coq/assumptions.cmake)
set(_dir ${WORK}/theorems)

if(MODE STREQUAL "check")
  # Nothing may be assumed in the development itself.
  file(GLOB _vs ${THEOREMS}/*.v)
  refuse_admitted(${_vs})
  file(REMOVE_RECURSE ${WORK})
  file(MAKE_DIRECTORY ${WORK}/coq/paper-section5)
  file(COPY ${DEFS}/Skateproof.v DESTINATION ${WORK}/coq/paper-section5)
  # The per-set script copies ${SRC} into ${WORK} and runs coq_makefile and make there (its -j2
  # changes little: Skateproof.v, then Region.v and Symmetry.v, then Assumptions.v).
  set(SRC ${THEOREMS})
  set(WORK ${_dir})
  include(${DEFS}/../check_coq.cmake)

elseif(MODE STREQUAL "assumptions")
  if(NOT EXISTS ${_dir}/Region.vo)
    message(FATAL_ERROR "${_dir}/Region.vo missing: the check test must run first")
  endif()
  file(REMOVE ${_dir}/Assumptions.vo)
  execute_process(COMMAND ${MAKE} -f CoqMakefile Assumptions.vo WORKING_DIRECTORY ${_dir}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "Assumptions.v does not check:\n${_out}\n${_err}")
  endif()
  message(STATUS "Print Assumptions output:\n${_out}")
  file(STRINGS ${THEOREMS}/Assumptions.v _prints REGEX "^Print Assumptions ")
  list(LENGTH _prints _nprints)
  check_assumptions("${_out}" ${_nprints} "${SKATEPROOF_COQ_REALS_AXIOMS}")
else()
  message(FATAL_ERROR "MODE must be check or assumptions")
endif()
