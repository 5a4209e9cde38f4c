# cmake -DEXE=<skateproof> -DROOT=<repo> -DWORK=<dir> -DCASE=<case> -P cli_refusals.cmake
# Refusals that once were successes (issue 25). Each CASE is its own CTest test (checks/CMakeLists.txt):
#   export-coq-verdict   export-coq states no theorem for a set certify does not certify: a violated
#                        set is exit 1 with certify's verified witness, an undecided one exit 3 with
#                        the reason, and neither leaves a file or directory behind;
#   export-coq-cases     export-coq --certificate takes only a certificate about exactly the file's
#                        cases (mu list, sign switch): exit 2, one line naming what differs;
#   params-validated     verify-certificate --params validates the parameter file as every command
#                        does: plant.J = 0 is exit 2 with the same line, even with a certificate
#                        made for those values;
#   det-hxi-underflow    eps5 = eps6 = 1e-200: det H_xi = eps5 eps6 / 2 != 0 although it underflows
#                        binary64; certify is certified in well under a second, says the sign and an
#                        outward enclosure, and never prints the value as 0;
#   numeric-options      every numeric option refuses NaN, a negative and a wrapped value (2^64 + 1):
#                        exit 2, one line naming the option and its range, nothing written;
#   table-repeated-mu    a grid with mu = [0, 0] (or any repeated value) is exit 2: file, key, problem.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_failures "")
set(_data "${ROOT}/tests/cli/data")
set(_paper "${ROOT}/data/params/paper-section5.toml")

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

function(expect_absent name path)
  if(EXISTS "${path}")
    set(_failures "${_failures}\n${name}: left ${path} behind" PARENT_SCOPE)
  endif()
endfunction()

if(CASE STREQUAL "export-coq-verdict")
  set(_num "[-+0-9.e]+")
  set(_pt "\\(alpha1, alpha2, eta_bar\\) = \\(${_num}, ${_num}, ${_num}\\)")
  expect(violated 1
         "^[^\n]*/export-coq-violated.toml: export-coq: transversality violated \\(19\\), case mu=0 \\(eps1, eps3\\) = \\(0.3, 0.912\\): det H_g_bar > 0 at ${_pt}, < 0 at ${_pt} \\(each sign verified by an interval evaluation at the point\\); nothing written to out/violated/coq\n$"
         export-coq "${_data}/export-coq-violated.toml" --out out/violated/coq)
  expect_absent(violated "${WORK}/out")
  # The witness is certify's, point for point.
  execute_process(COMMAND "${EXE}" certify "${_data}/export-coq-violated.toml" --no-constants
                  WORKING_DIRECTORY "${WORK}" OUTPUT_VARIABLE _cert_out RESULT_VARIABLE _rc)
  execute_process(COMMAND "${EXE}" export-coq "${_data}/export-coq-violated.toml" --out x
                  WORKING_DIRECTORY "${WORK}" ERROR_VARIABLE _coq_err)
  string(REGEX MATCH "VIOLATED: det > 0 at \\(([^)]*)\\), det < 0 at \\(([^)]*)\\)" _m "${_cert_out}")
  set(_pos "${CMAKE_MATCH_1}")
  set(_neg "${CMAKE_MATCH_2}")
  if(NOT _rc EQUAL 1 OR _pos STREQUAL "" OR
     NOT _coq_err MATCHES "> 0 at \\(alpha1, alpha2, eta_bar\\) = \\(${_pos}\\), < 0 at \\(alpha1, alpha2, eta_bar\\) = \\(${_neg}\\)")
    set(_failures "${_failures}\nwitness: certify says '${_m}' (exit ${_rc}), export-coq '${_coq_err}'")
  endif()
  # Into an existing directory: nothing is written there either.
  file(MAKE_DIRECTORY "${WORK}/existing")
  expect(violated-existing-dir 1 "transversality violated"
         export-coq "${_data}/export-coq-violated.toml" --out existing)
  file(GLOB _left "${WORK}/existing/*")
  if(_left OR NOT IS_DIRECTORY "${WORK}/existing")
    set(_failures "${_failures}\nviolated-existing-dir: ${WORK}/existing changed: ${_left}")
  endif()
  # Undecided within the budget (a transverse but thin set, checks/certify_undecided.cmake):
  # exit 3 with the reason, the budget named by its option.
  file(READ "${_paper}" _t)
  string(REPLACE "eps4 = 0.64" "eps4 = 0.052" _t "${_t}")
  file(WRITE "${WORK}/near.toml" "${_t}")
  expect(undecided 3
         "^near.toml: export-coq: undecided: case mu=0 \\(eps1, eps3\\) = \\(0.15, 0.8\\) not decided: box budget reached \\(64 boxes per case, --max-boxes\\)[^\n]*; nothing written to out/near\n$"
         export-coq near.toml --out out/near --max-boxes 64)
  expect_absent(undecided "${WORK}/out")
  # The certified set is still exported, from sampling and from its certificate.
  expect(certified 0 "^wrote out/paper \\(4 cases\\)\n$" export-coq "${_paper}" --out out/paper)
  expect(certified-certificate 0 "^wrote out/paper-cert \\(4 cases\\)\n$"
         export-coq "${_paper}" --out out/paper-cert
         --certificate "${ROOT}/proofs/certificates/paper-section5.cert")

elseif(CASE STREQUAL "export-coq-cases")
  # A certificate for mu = [0] only (two cases), offered for the paper's set (mu = [0, 1]).
  file(READ "${_paper}" _t)
  string(REPLACE "mu = [0, 1]" "mu = [0]" _t0 "${_t}")
  file(WRITE "${WORK}/mu0.toml" "${_t0}")
  execute_process(COMMAND "${EXE}" certify mu0.toml --no-constants --certificate mu0.cert
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "certify mu0.toml --certificate: exit ${rc}")
  endif()
  expect(mu0-for-paper 2
         "^mu0.cert: param transverse.mu: the certificate is about mu = \\[0\\], [^\n]*paper-section5.toml has mu = \\[0, 1\\] \\(a certificate for another parameter file\\)\n$"
         export-coq "${_paper}" --certificate mu0.cert --out out/mu0)
  expect_absent(mu0-for-paper "${WORK}/out")
  # Its second case relabelled as the first: case (0, +) twice, (0, -) missing.
  file(READ "${WORK}/mu0.cert" _c)
  string(REPLACE "\ncase 1 mu 0 eps_sign -1 " "\ncase 1 mu 0 eps_sign 1 " _dup "${_c}")
  if(_dup STREQUAL _c)
    message(FATAL_ERROR "could not relabel case 1 of mu0.cert")
  endif()
  file(WRITE "${WORK}/dup.cert" "${_dup}")
  expect(duplicated-case 2
         "^dup.cert: case 1: line [0-9]+ is mu 0 eps_sign 1, but case 1 of mu0.toml is mu 0 eps_sign -1 \\(a certificate for another parameter file\\)\n$"
         export-coq mu0.toml --certificate dup.cert --out out/dup)
  expect_absent(duplicated-case "${WORK}/out")
  # Without the sign switch the file asks for one case; the certificate has two.
  string(REPLACE "sign_switch = true" "sign_switch = false" _t1 "${_t0}")
  file(WRITE "${WORK}/mu0-plus.toml" "${_t1}")
  expect(sign-switch 2
         "^mu0.cert: param transverse.sign_switch: the certificate has sign_switch true, mu0-plus.toml has false"
         export-coq mu0-plus.toml --certificate mu0.cert --out out/plus)
  expect_absent(sign-switch "${WORK}/out")
  # The certificate of the file itself is taken.
  expect(own 0 "^wrote out/own \\(2 cases\\)\n$" export-coq mu0.toml --certificate mu0.cert --out out/own)

elseif(CASE STREQUAL "params-validated")
  set(_line "plant-J-zero.toml: plant.J: must be positive\n$")
  expect(verify-certificate 2 "^[^\n]*${_line}"
         verify-certificate "${_data}/plant-J-zero.cert" --params "${_data}/plant-J-zero.toml")
  expect(verify-certificate-paper 2 "^[^\n]*${_line}"
         verify-certificate "${ROOT}/proofs/certificates/paper-section5.cert"
         --params "${_data}/plant-J-zero.toml")
  expect(certify 2 "^[^\n]*${_line}" certify "${_data}/plant-J-zero.toml")
  # check: the line on stderr, and on stdout only its closing counts.
  set(EXPECT_MANY_LINES ON)
  set(_counts "0 ok, 0 FAIL, 0 undecided, 1 bad input\n")
  expect(check 2 "^${_counts}[^\n]*${_line}" check "${_data}/plant-J-zero.toml")
  expect(check-with-certificate 2 "^${_counts}[^\n]*${_line}"
         check "${_data}/plant-J-zero.toml" --certificates "${_data}")
  set(EXPECT_MANY_LINES OFF)
  expect(export-coq 2 "^[^\n]*${_line}" export-coq "${_data}/plant-J-zero.toml" --out out)
  expect_absent(export-coq "${WORK}/out")
  # Without --params the certificate alone is judged (its values are its own claim).
  expect(no-params 0 "valid: 1 cases" verify-certificate "${_data}/plant-J-zero.cert")

elseif(CASE STREQUAL "det-hxi-underflow")
  file(READ "${_paper}" _t)
  string(REPLACE "eps5 = 0.6" "eps5 = 1e-200" _t "${_t}")
  string(REPLACE "eps6 = 0.6" "eps6 = 1e-200" _t "${_t}")
  file(WRITE "${WORK}/tiny56.toml" "${_t}")
  string(REPLACE "eps5 = 1e-200" "eps5 = -1e-200" _neg "${_t}")
  file(WRITE "${WORK}/tiny56-neg.toml" "${_neg}")
  string(TIMESTAMP _t0 "%s")
  expect(certify 0
         "Hypothesis 2: det H_xi\\(beta\\) = eps5 eps6 / 2 > 0 for all beta \\(Lemma det_H_xi_const\\), in \\[0, 4.94065646e-324\\] \\(underflows binary64; the sign is that of eps5 eps6, exactly\\);.*Verdict: certified"
         certify tiny56.toml)
  expect(certify-negative 0
         "det H_xi\\(beta\\) = eps5 eps6 / 2 < 0 for all beta \\(Lemma det_H_xi_const\\), in \\[-4.94065646e-324, -?0\\] \\(underflows.*Verdict: certified"
         certify tiny56-neg.toml)
  expect(certify-json 0
         "\"det_Hxi\": {\n *\"contains_half_eps5_eps6\": true,\n *\"half_eps5_eps6\": null,\n *\"search_lower\": [^\n]*\n *\"search_upper\": [^\n]*\n *\"sign\": 1,\n *\"value_lower\": 0.0,\n *\"value_upper\": 5e-324\n"
         certify tiny56.toml --json --no-constants)
  # The gate says what certify says (it said FAIL: det H_xi is not proven ... != 0, after 90 s).
  expect(check 0 "^tiny56.toml: ok: [^\n]*certified now \\(4 cases\\)" check --certify tiny56.toml)
  # The paper's set: the identity's enclosure, to the last digit.
  expect(paper 0
         "Hypothesis 2: det H_xi\\(beta\\) = eps5 eps6 / 2 > 0 for all beta \\(Lemma det_H_xi_const\\), in \\[0.179999999, 0.18\\]; cross-check over beta: \\[0.179133425, 0.180866575\\]\n"
         certify "${_paper}" --no-constants)
  string(TIMESTAMP _t1 "%s")
  math(EXPR _secs "${_t1} - ${_t0}")
  # Six runs of about 0.1 s each (it was 90 s for one); generous for a loaded machine.
  if(_secs GREATER 20)
    set(_failures "${_failures}\ntiming: the six runs took ${_secs} s")
  endif()

elseif(CASE STREQUAL "numeric-options")
  set(_wrap 18446744073709551617)  # 2^64 + 1: 1 modulo 2^64
  set(_grid "${ROOT}/data/grids/small.toml")
  set(_bounds "${ROOT}/data/bounds/paper-section5.toml")
  set(_cert "${ROOT}/proofs/certificates/paper-section5.cert")
  # option(<option> <message regex> <arg>...): each of nan, -5 and 2^64 + 1 is refused.
  function(option opt match)
    foreach(v nan -5 ${_wrap})
      expect("${ARGV2} ${opt} ${v}" 2 "^[^\n]*${opt}: ${match}" ${ARGN} ${opt} ${v})
    endforeach()
    set(_failures "${_failures}" PARENT_SCOPE)
  endfunction()
  set(_whole "must be a whole number from")
  set(_real "must be (a number )?[>]=? ")
  option(--tolerance "${_real}1e-09 and <= 1" certify "${_paper}")
  option(--max-boxes "${_whole} 1 to 1000000000000" certify "${_paper}")
  option(--max-seconds "${_real}0 and <= 1e\\+09" certify "${_paper}")
  option(--threads "${_whole} 0 to 4096" certify "${_paper}")
  option(--certificate-slack "${_real}0 and <= 0.5" certify "${_paper}" --certificate out/c.cert)
  option(--certificate-slack "${_real}0 and <= 0.5" bounds "${_paper}" --reference "${_bounds}"
         --certificate out/b.cert)
  option(--max-boxes "${_whole} 1 to 1000000000000" bounds "${_paper}" --reference "${_bounds}")
  option(--threads "${_whole} 0 to 4096" bounds "${_paper}" --reference "${_bounds}")
  option(--tolerance "${_real}1e-09 and <= 1" table "${_grid}" --out out/table)
  option(--max-boxes "${_whole} 1 to 1000000000000" table "${_grid}" --out out/table)
  option(--threads "${_whole} 0 to 4096" table "${_grid}" --out out/table)
  option(--level "${_whole} 0 to 8" export-coq "${_paper}" --out out/coq)
  option(--margin "${_real}0.5 and <= 1" export-coq "${_paper}" --out out/coq)
  option(--max-boxes "${_whole} 1 to 1000000000000" export-coq "${_paper}" --out out/coq)
  option(--max-seconds "${_real}0 and <= 1e\\+09" export-coq "${_paper}" --out out/coq)
  option(--threads "${_whole} 0 to 4096" verify-certificate "${_cert}")
  option(--max-evaluations "[^\n]*1 to 1099511627776" verify-certificate "${_cert}")
  option(--threads "${_whole} 0 to 4096" map "${ROOT}/data/slices/small.toml" --out out/map
         --no-plots)
  option(--threads "${_whole} 0 to 4096" montecarlo "${ROOT}/data/campaigns/paper-section5.toml"
         --out out/mc)
  option(--grace "${_real}0 and <= 3600" montecarlo "${ROOT}/data/campaigns/paper-section5.toml"
         --out out/mc)
  option(--stall-timeout "${_real}0 and <= 1e\\+06" montecarlo
         "${ROOT}/data/campaigns/paper-section5.toml" --out out/mc)
  option(--t-end "must be > 0 and <= 70 s" simulate "${ROOT}/data/scenarios/paper-section5.toml"
         --out out/sim --no-plots)
  foreach(v nan -5/3 1/-5 ${_wrap}/${_wrap} 4294967297/4294967298 1/2x)
    expect("montecarlo --shard ${v}" 2
           "^--shard: [^\n]*: expected I/N with 1 <= I <= N <= 2147483647\n$"
           montecarlo "${ROOT}/data/campaigns/paper-section5.toml" --out out/mc --shard ${v})
  endforeach()
  expect_absent(numeric-options "${WORK}/out")

elseif(CASE STREQUAL "table-repeated-mu")
  file(READ "${ROOT}/data/grids/small.toml" _g)
  string(REPLACE "mu = [0, 1]" "mu = [0, 0]" _g0 "${_g}")
  file(WRITE "${WORK}/repeated-mu.toml" "${_g0}")
  expect(mu 2 "^repeated-mu.toml: grid.mu: duplicate value 0 \\(each value at most once\\)\n$"
         table repeated-mu.toml --out out)
  string(REPLACE "eps3 = [0.15, 0.8]" "eps3 = [0.8, 0.15, 0.8]" _g1 "${_g}")
  file(WRITE "${WORK}/repeated-eps.toml" "${_g1}")
  expect(eps 2 "^repeated-eps.toml: grid.eps3: duplicate value 0.8 \\(each value at most once\\)\n$"
         table repeated-eps.toml --out out)
  expect_absent(table "${WORK}/out")
  # The parameter file refuses a repeated mu as well.
  file(READ "${_paper}" _t)
  string(REPLACE "mu = [0, 1]" "mu = [1, 1]" _t "${_t}")
  file(WRITE "${WORK}/repeated-mu-params.toml" "${_t}")
  expect(params 2 "^repeated-mu-params.toml: transverse.mu: duplicate value\n$"
         certify repeated-mu-params.toml)

else()
  message(FATAL_ERROR "cli_refusals.cmake: unknown CASE '${CASE}'")
endif()

if(_failures)
  message(FATAL_ERROR "${CASE}:${_failures}")
endif()
message("${CASE}: every case refused as it should")
