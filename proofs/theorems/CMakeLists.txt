# The exact transversality region of (35)-(37) for every epsilon at once (Region.v), stated on
# the shared definitions of proofs/coq/paper-section5/Skateproof.v. Two tests, label coq:
#   coq_theorems_check:       coqc (through coq_makefile, one job) checks the development;
#   coq_theorems_assumptions: `Print Assumptions` of the main theorems lists only the axioms of
#                             Coq's classical reals (fails on an Admitted lemma or any Axiom).
# Registered before, and independently of, the per-parameter-set Coq tests of the parent.
find_program(SKATEPROOF_THEOREMS_COQ_MAKEFILE coq_makefile)
find_program(SKATEPROOF_THEOREMS_COQC coqc)
# coq_makefile writes a GNU makefile, whatever CMake's generator is.
find_program(SKATEPROOF_THEOREMS_MAKE NAMES gmake make)
if(NOT SKATEPROOF_THEOREMS_COQ_MAKEFILE OR NOT SKATEPROOF_THEOREMS_COQC
   OR NOT SKATEPROOF_THEOREMS_MAKE)
  message(STATUS "coqc/coq_makefile/make not found: the Coq region theorem tests are not registered")
  return()
endif()

set(_args -DTHEOREMS=${CMAKE_CURRENT_SOURCE_DIR}
          -DDEFS=${CMAKE_CURRENT_SOURCE_DIR}/../coq/paper-section5
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DCOQ_MAKEFILE=${SKATEPROOF_THEOREMS_COQ_MAKEFILE}
          -DMAKE=${SKATEPROOF_THEOREMS_MAKE})
add_test(NAME coq_theorems_check
         COMMAND ${CMAKE_COMMAND} ${_args} -DMODE=check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_theorems.cmake)
# About 20 s on one busy core; the timeout leaves room for a slow runner.
set_tests_properties(coq_theorems_check PROPERTIES LABELS coq TIMEOUT 300 PROCESSORS 1
                     FIXTURES_SETUP coq_theorems)
add_test(NAME coq_theorems_assumptions
         COMMAND ${CMAKE_COMMAND} ${_args} -DMODE=assumptions
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_theorems.cmake)
set_tests_properties(coq_theorems_assumptions PROPERTIES LABELS coq TIMEOUT 120 PROCESSORS 1
                     FIXTURES_REQUIRED coq_theorems)
