# cmake -DEXE=skateproof -DROOT=<repo> -DWORK=<dir> -DEXPECT_SCRIPT=expect_exit.cmake -P regime_records.cmake
# The Appendix records end to end, for the proven-regime set:
# 1. `bounds --certificate` writes a certificate with the question and every record;
# 2. verify-certificate with --params and --reference re-verifies them and prints the regime
#    verdict and the four limsups, recomputed by the checker;
# 3. the same records relabelled to |eta_bar| <= 0 (true claims about another question) are
#    valid alone, and rejected with the key that differs once bound to the reference;
# 4. check with the regime gate decides from the current certificate's records.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_p ${ROOT}/data/params/proven-regime.toml)
set(_b ${ROOT}/data/bounds/proven-regime.toml)
set(_cert ${WORK}/proven-regime.cert)
function(expect code match)
  string(REPLACE ";" "|" _cmd "${ARGN}")
  execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DCMD=${_cmd}" "-DMATCH=${match}"
                          -P ${EXPECT_SCRIPT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}")
  endif()
endfunction()
expect(0 "Predicted limsups" ${EXE} bounds ${_p} --reference ${_b} --certificate ${_cert})
expect(0 "valid: 40 Appendix records [(]4 cases x 10 kinds[)].*question [(]= .*proven-regime.toml, bit for bit[)].*re-verified: kappa [|]eps5[|] <= 0.40[0-9]* < 1: the Appendix regime is proven.*limsup [|]x4~[|] <= 0.04[0-9]*, [|]x5~[|] <= [0-9.]+, [|]z_g[|] <= [0-9.]+, [|]g~[|] <= [0-9.]+"
       ${EXE} verify-certificate ${_cert} --params ${_p} --reference ${_b})
# Relabel every record and the question to eta_bar in [0, 0].
file(READ ${_cert} _text)
string(REGEX MATCH "eta_bar (-0x[0-9a-fp.+-]+) (0x[0-9a-fp.+-]+) u_r_max" _m "${_text}")
set(_lo ${CMAKE_MATCH_1})
set(_hi ${CMAKE_MATCH_2})
if(NOT _lo OR NOT _hi)
  message(FATAL_ERROR "no question line in ${_cert}")
endif()
string(REPLACE "eta_bar ${_lo} ${_hi} " "eta_bar -0x0p+0 0x0p+0 " _relabelled "${_text}")
string(REPLACE "eta_bar -0x0p+0 0x0p+0 " "eta_bar 0x0p+0 0x0p+0 " _relabelled "${_relabelled}")
file(WRITE ${WORK}/relabelled.cert "${_relabelled}")
expect(0 "question [(]as the records state it; --reference binds it[)]: controller [(]24[)], [|]eta_bar[|] <= 0,"
       ${EXE} verify-certificate ${WORK}/relabelled.cert --params ${_p})
expect(1 "relabelled.cert: question [(]line [0-9]+[)]: reference_class.eta_bar_max [(]-lo[)]: the records are about 0x0p[+]0 but .*proven-regime.toml gives -0x1.c7ae147ae147bp-1 [(]records for another question[)]"
       ${EXE} verify-certificate ${WORK}/relabelled.cert --params ${_p} --reference ${_b})
# The gate from the records: the certificate is current for the params file (made from it).
expect(0 "proven-regime.toml: ok: .*certificate .*proven-regime.cert verified.*Appendix regime for .*proven-regime.toml: proven: kappa [|]eps5[|] <= 0.40[0-9]* < 1 [(]the certificate's records, re-verified[)]"
       ${EXE} check ${_p} --certificates ${WORK})
