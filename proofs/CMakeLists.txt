# Certificates: every committed proofs/certificates/<set>.cert is re-verified by the
# independent checker against data/params/<set>.toml; the test fails when the certificate is
# invalid or stale (the parameter file changed since it was written).
file(GLOB _certs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/certificates/*.cert)
if(TARGET skateproof)
  foreach(_cert ${_certs})
    get_filename_component(_set ${_cert} NAME_WE)
    add_test(NAME certificate_${_set}
             COMMAND skateproof verify-certificate ${_cert}
                     --params ${PROJECT_SOURCE_DIR}/data/params/${_set}.toml)
    set_tests_properties(certificate_${_set} PROPERTIES LABELS certificate TIMEOUT 600)
  endforeach()
  # The one command that regenerates them whole (scripts/regenerate-certificates.sh, shared with
  # proofs/README.md and the target below) writes exactly the committed files.
  find_program(SKATEPROOF_BASH bash)
  if(SKATEPROOF_BASH)
    add_test(NAME certificate_regenerate
             COMMAND ${CMAKE_COMMAND} -DBASH=${SKATEPROOF_BASH} -DEXE=$<TARGET_FILE:skateproof>
                     -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_check.cmake)
    set_tests_properties(certificate_regenerate PROPERTIES LABELS certificate TIMEOUT 300)
    add_custom_target(regenerate-certificates
                      COMMAND ${SKATEPROOF_BASH} ${PROJECT_SOURCE_DIR}/scripts/regenerate-certificates.sh
                              --exe $<TARGET_FILE:skateproof>
                      DEPENDS skateproof
                      COMMENT "Regenerating proofs/certificates/*.cert (scripts/regenerate-certificates.sh)"
                      VERBATIM)
  endif()
endif()

# The exact transversality region, every epsilon at once (proofs/theorems/, label coq). It
# does its own find_program, so it comes before the early return() below.
add_subdirectory(theorems)

# The ledger of the paper's claims (proofs/CLAIMS.md): every row's command still shows what the
# row says. It runs other tests of this build through ctest, so it needs them built.
if(TARGET skateproof)
  add_test(NAME claims
           COMMAND ${CMAKE_COMMAND} -DLEDGER=${CMAKE_CURRENT_SOURCE_DIR}/CLAIMS.md
                   -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                   -DCTEST=${CMAKE_CTEST_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/claims.cmake)
  set_tests_properties(claims PROPERTIES LABELS claims TIMEOUT 1800 RUN_SERIAL TRUE)
endif()

# Kernel-checked proofs: for every committed development proofs/coq/<set>/ of a
# shipped parameter set data/params/<set>.toml, two tests (label coq):
#   coq_fresh_<set>: `skateproof export-coq` regenerated from the parameter file equals the
#                    committed files (fails when the parameter file or the generator changed);
#   coq_check_<set>: coqc (through coq_makefile, 2 jobs) checks the committed development.
find_program(SKATEPROOF_COQC coqc)
find_program(SKATEPROOF_COQ_MAKEFILE coq_makefile)
if(NOT SKATEPROOF_COQC OR NOT SKATEPROOF_COQ_MAKEFILE)
  message(STATUS "coqc/coq_makefile not found: the Coq proof tests are not registered")
  return()
endif()

# The Admitted/axiom checks of every Coq test can fail (proofs/coq/assumptions.cmake).
add_test(NAME coq_assumption_checks_must_fail
         COMMAND ${CMAKE_COMMAND} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/assumptions-selftest
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/coq/assumptions_selftest.cmake)
set_tests_properties(coq_assumption_checks_must_fail PROPERTIES LABELS proofs TIMEOUT 60)

file(GLOB _coq_projects CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/coq/*/_CoqProject)
foreach(_proj ${_coq_projects})
  get_filename_component(_dir ${_proj} DIRECTORY)
  get_filename_component(_set ${_dir} NAME)
  set(_params ${PROJECT_SOURCE_DIR}/data/params/${_set}.toml)
  add_test(NAME coq_check_${_set}
           COMMAND ${CMAKE_COMMAND} -DSRC=${_dir} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/coq/${_set}
                   -DCOQ_MAKEFILE=${SKATEPROOF_COQ_MAKEFILE} -DMAKE=${CMAKE_MAKE_PROGRAM}
                   -DASSUMPTIONS_FILE=All.v
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/coq/check_coq.cmake)
  # The paper's set takes about a minute on 2 cores; the timeout leaves room for a slow runner.
  set_tests_properties(coq_check_${_set} PROPERTIES LABELS coq TIMEOUT 600 PROCESSORS 2)
  if(TARGET skateproof)
    add_test(NAME coq_fresh_${_set}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DPARAMS=${_params}
                     -DCOMMITTED=${_dir} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/coq-fresh/${_set}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/coq/check_fresh.cmake)
    set_tests_properties(coq_fresh_${_set} PROPERTIES LABELS coq TIMEOUT 120)
  endif()
endforeach()
