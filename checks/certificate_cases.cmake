# cmake -DEXE=... -DROOT=<repo> -DWORK=<dir> -DEXPECT_SCRIPT=expect_exit.cmake -P certificate_cases.cmake
# Builds WORK/data/params + WORK/proofs/certificates from the paper's set and checks that
# (1) an edited parameter file makes its certificate stale: the gate certifies instead (exit 0);
# (2) a certificate whose claimed L was changed is rejected by the checker: exit 1.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/data/params" "${WORK}/proofs/certificates")
set(_p "${WORK}/data/params/paper-section5.toml")
set(_c "${WORK}/proofs/certificates/paper-section5.cert")
file(READ "${ROOT}/data/params/paper-section5.toml" _params)
file(READ "${ROOT}/proofs/certificates/paper-section5.cert" _cert)

file(WRITE "${_p}" "${_params}# edited\n")
file(WRITE "${_c}" "${_cert}")
execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DCMD=${EXE}|check|${_p}"
                        "-DMATCH=ok: certified now.*is stale" -P "${EXPECT_SCRIPT}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stale certificate case failed")
endif()

file(WRITE "${_p}" "${_params}")
string(REGEX REPLACE "\nresult L [^\n]*\n" "\nresult L 0x1p-4\n" _bad "${_cert}")
if(_bad STREQUAL _cert)
  message(FATAL_ERROR "could not tamper with the certificate")
endif()
file(WRITE "${_c}" "${_bad}")
execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DCMD=${EXE}|check|${_p}"
                        "-DMATCH=FAIL: committed certificate .* is invalid" -P "${EXPECT_SCRIPT}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tampered certificate case failed")
endif()
