# cmake -DEXE=... -DROOT=<repo> -DWORK=<dir> -DEXPECT_SCRIPT=expect_exit.cmake -P certificate_cases.cmake
# Builds WORK/data/params + WORK/proofs/certificates from the paper's set and checks that
# (1) an edited parameter file makes its certificate stale: the gate certifies instead (exit 0);
# (2) a certificate whose claimed L was changed is rejected by the checker: exit 1;
# (3), (4) below: a certificate is about values (binding forgeries: tests/checker/binding_test.cpp);
# (5) verdicts on stdout, diagnostics on stderr; (6), (7) tampered Appendix constants (κ and
# ‖H̄_g⁻¹‖ records); (8) tampered ε_f and D records.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/data/params" "${WORK}/proofs/certificates")
set(_p "${WORK}/data/params/paper-section5.toml")
set(_c "${WORK}/proofs/certificates/paper-section5.cert")
file(READ "${ROOT}/data/params/paper-section5.toml" _params)
file(READ "${ROOT}/proofs/certificates/paper-section5.cert" _cert)

file(WRITE "${_p}" "${_params}# edited\n")
file(WRITE "${_c}" "${_cert}")
execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=0 "-DCMD=${EXE}|check|${_p}"
                        "-DMATCH=ok: .*certified now.*is stale" -P "${EXPECT_SCRIPT}"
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

# (3) The certificate is about values: `verify-certificate --params` compares them bit for bit.
# A comment-only edit keeps the values (valid, with a note); another ε4 or a [gate] min_margin
# the certificate does not state is a certificate for other values (exit 1, with the key);
# an unreadable parameter file is bad input (exit 2, one line).
string(REPLACE "eps4 = 0.64" "eps4 = 0.03" _eps4 "${_params}")
function(_verify expect text match)
  file(WRITE "${WORK}/other.toml" "${text}")
  execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect}
                          "-DCMD=${EXE}|verify-certificate|${_c}|--params|${WORK}/other.toml"
                          "-DMATCH=${match}" -P "${EXPECT_SCRIPT}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "verify-certificate --params case '${match}' failed")
  endif()
endfunction()
file(WRITE "${_c}" "${_cert}")
_verify(0 "${_params}# edited\n" "valid: 4 cases.*note: stale file hash")
_verify(1 "${_eps4}" "params: transverse.eps4: the certificate is about 0x1.47ae147ae147bp-1 but")
_verify(1 "${_params}\n[gate]\nmin_margin = 0.005\n" "params: gate.min_margin")
_verify(2 "${_params}\n[plant]\n" "other.toml: \\(file\\): TOML syntax error")

# (4) The gate on the ε4 = 0.03 set with the paper's certificate beside it: the hash says
# stale, so the set is certified and the sign change of det H_g_bar is found (exit 1).
file(WRITE "${_p}" "${_eps4}")
execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=1 "-DCMD=${EXE}|check|${_p}"
                        "-DMATCH=FAIL: transversality violated" -P "${EXPECT_SCRIPT}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "other-values set case failed")
endif()

# (5) A verdict is a result, on stdout, whatever it says, followed by the counts line; stderr
# stays empty. Bad input is a diagnostic: one line on stderr, on stdout only the counts.
execute_process(COMMAND "${EXE}" check "${_p}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES "^[^\n]*: FAIL: [^\n]*\n0 ok, 1 FAIL, 0 undecided, 0 bad input\n$"
   OR NOT err STREQUAL "")
  message(FATAL_ERROR "check FAIL: exit ${rc}, stdout '${out}', stderr '${err}'")
endif()
execute_process(COMMAND "${EXE}" check "${WORK}/absent.toml" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT out STREQUAL "0 ok, 0 FAIL, 0 undecided, 1 bad input\n" OR NOT err MATCHES "^[^\n]*absent.toml: \\(file\\): [^\n]*\n$")
  message(FATAL_ERROR "check on a missing file: exit ${rc}, stdout '${out}', stderr '${err}'")
endif()

# (6) The Appendix constants are re-verified too (kappa24 records, docs/certificate.md): a
# record whose `upper` is below its largest box bound, and a box whose claimed κ bound is false,
# are rejected with their line and reason (exit 1), the false one with a point that refutes it.
string(REGEX MATCH "\nconstant 2 kappa24 [^\n]* upper (0x[^ ]+) boxes [0-9]+\n([0-9 ]+) (0x[^\n]+)\n"
       _k "${_cert}")
if(NOT _k)
  message(FATAL_ERROR "the shipped certificate has no kappa24 record 2")
endif()
set(_upper "${CMAKE_MATCH_1}")
set(_box "${CMAKE_MATCH_2}")
set(_bound "${CMAKE_MATCH_3}")
string(REPLACE "+" "\\+" _upper_re "${_upper}")
function(_tampered text match)
  file(WRITE "${WORK}/kappa.cert" "${text}")
  execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=1
                          "-DCMD=${EXE}|verify-certificate|${WORK}/kappa.cert|--params|${_p}"
                          "-DMATCH=${match}" -P "${EXPECT_SCRIPT}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tampered kappa case '${match}' failed")
  endif()
endfunction()
file(WRITE "${_p}" "${_params}")
string(REPLACE " upper ${_upper} " " upper 0x1p+3 " _t "${_cert}")
_tampered("${_t}" "constant 2 \\(line [0-9]+, kappa24\\): upper: claimed 0x1p\\+3 but the largest box bound is ${_upper_re}")
string(REPLACE "\n${_box} ${_bound}\n" "\n${_box} 0x1p+0\n" _t "${_cert}")
_tampered("${_t}" "constant 2 \\(line [0-9]+, kappa24\\): box 0 \\(line [0-9]+: ${_box}\\): bound: claimed 0x1p\\+0 is false: kappa >= ")

# (7) Likewise the inv_hg records (‖H̄_g⁻¹‖_F over cells of α × η̄): a tampered `upper`, and a
# box claiming 1/16 (‖H̄_g⁻¹‖₂ ≥ 1/‖H̄_g‖_F > 1/16 everywhere here), refuted at a point.
string(REGEX MATCH "\nconstant 6 inv_hg [^\n]* upper (0x[^ ]+) boxes [0-9]+\n([0-9 ]+) (0x[^\n]+)\n"
       _h "${_cert}")
if(NOT _h)
  message(FATAL_ERROR "the shipped certificate has no inv_hg record 6")
endif()
set(_hupper "${CMAKE_MATCH_1}")
set(_hbox "${CMAKE_MATCH_2}")
set(_hbound "${CMAKE_MATCH_3}")
string(REPLACE "+" "\\+" _hupper_re "${_hupper}")
string(REPLACE "+" "\\+" _hbound_re "${_hbound}")
string(REPLACE " upper ${_hupper} boxes" " upper 0x1p+9 boxes" _t "${_cert}")
_tampered("${_t}" "constant 6 \\(line [0-9]+, inv_hg\\): upper: claimed 0x1p\\+9 but the largest box bound is ${_hupper_re}")
string(REGEX REPLACE "(\nconstant 6 inv_hg [^\n]*\n${_hbox}) ${_hbound_re}\n" "\\1 0x1p-4\n" _t "${_cert}")
_tampered("${_t}" "constant 6 \\(line [0-9]+, inv_hg\\): box 0 \\(line [0-9]+: ${_hbox}\\): bound: claimed 0x1p-4 is false: \\|\\|H_g_bar\\^-1\\|\\|_F >= ")

# (8) Likewise the records of ε_f and D: an x4_star record's tampered `upper`, and an f_g box
# claiming |f_g| <= 0, refuted at its centre (|f_g| >= |atan w| vanishes on a curve only).
string(REGEX MATCH "\nconstant 13 x4_star [^\n]* upper (0x[^ ]+) boxes [0-9]+\n" _x "${_cert}")
set(_xupper "${CMAKE_MATCH_1}")
string(REGEX MATCH "\nconstant 9 f_g [^\n]*\n([0-9 ]+) (0x[^\n]+)\n" _f "${_cert}")
set(_fbox "${CMAKE_MATCH_1}")
if(NOT _x OR NOT _f)
  message(FATAL_ERROR "the shipped certificate has no x4_star record 13 or no f_g record 9")
endif()
string(REPLACE "+" "\\+" _xupper_re "${_xupper}")
string(REGEX REPLACE "(\nconstant 13 x4_star [^\n]*) upper ${_xupper_re} boxes" "\\1 upper 0x1p+9 boxes"
       _t "${_cert}")
_tampered("${_t}" "constant 13 \\(line [0-9]+, x4_star\\): upper: claimed 0x1p\\+9 but the largest box bound is ${_xupper_re}")
string(REGEX REPLACE "(\nconstant 9 f_g [^\n]*\n${_fbox}) 0x[^\n]+\n" "\\1 0x0p+0\n" _t "${_cert}")
_tampered("${_t}" "constant 9 \\(line [0-9]+, f_g\\): box 0 \\(line [0-9]+: ${_fbox}\\): bound: claimed 0x0p\\+0 is false: \\|f_g\\| >= ")
