# cmake -DEXE=<skateproof> -DROOT=<repo> -DWORK=<dir> -DCASE=<case> -P cli_grammar.cmake
# One command-line grammar for every subcommand (issue 27). Each CASE is its own CTest test
# (checks/CMakeLists.txt), run in an empty scratch folder WORK:
#   no-plots        the flag is --no-plots in simulate and map; the other spelling is exit 2
#                   naming --no-plots;
#   help            `skateproof` alone and `skateproof help` list the commands (exit 0),
#                   `skateproof help CMD` is CMD's --help, `help nosuch` is exit 2 with the nearest;
#   nearest-option  a mistyped option (--tolerence) is exit 2 naming the nearest (--tolerance);
#   output-paths    every output path is checked before any work: `check --junit missing/dir/j.xml`
#                   (and --json) is exit 2 before any set is judged (no verdict line), so is
#                   `certify --certificate missing/dir/x.cert`;
#   default-outputs without --out, export-coq, simulate, map, table write under out/ and say so
#                   ("wrote ..." or their result line), and nothing else appears in the folder;
#   check-summary   check ends with "N ok, M FAIL, K undecided, J bad input", and --json FILE
#                   holds the same counts and one entry per file;
#   wrong-kind      a file of the wrong kind is named as such (simulate PARAMS.toml, bounds
#                   --reference <reference chart>, certify SCENARIO.toml);
#   control-mu      control prints mu as an integer;
#   simulate-t-end  simulate --t-end 6 reports the part that ran: 1 breakpoint, the phases
#                   [0, 5) and [5, 6], summary.json with t_reached 6.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_failures "")
set(_paper "${ROOT}/data/params/paper-section5.toml")
set(_scen "${ROOT}/data/scenarios/paper-section5.toml")

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

if(CASE STREQUAL "no-plots")
  expect(simulate-old 2 "unknown option '--no-plot'; did you mean '--no-plots'\\?"
         simulate "${_scen}" --t-end 1 --no-plot --out sim)
  expect(map-old 2 "unknown option '--no-plot'; did you mean '--no-plots'\\?"
         map "${ROOT}/data/slices/small.toml" --no-plot --out map/small)
  expect(map-new 0 "^map/small.csv: " map "${ROOT}/data/slices/small.toml" --no-plots --out map/small)
  expect(simulate-new 0 "wrote sim \\(timeseries.csv, summary.txt, summary.json\\)\n$"
         simulate "${_scen}" --t-end 1 --no-plots --out sim)
  if(EXISTS "${WORK}/sim/plots.gp" OR EXISTS "${WORK}/map/small.png")
    set(_failures "${_failures}\n--no-plots: a plot was written")
  endif()

elseif(CASE STREQUAL "help")
  set(EXPECT_MANY_LINES ON)  # `skateproof` alone prints the usage text
  expect(alone 2 "Subcommands:.*certify.*simulate.*check")
  expect(help 0 "^skateproof: verification suite.*Subcommands:.*certify.*simulate.*check" help)
  expect(help-check 0 "^CI gate: .*--junit.*Exit codes: " help check)
  execute_process(COMMAND "${EXE}" check --help OUTPUT_VARIABLE _direct)
  if(NOT _last_out STREQUAL _direct)
    set(_failures "${_failures}\nhelp check: not the text of check --help")
  endif()
  expect(help-typo 2 "^skateproof help: unknown subcommand 'chek'; did you mean 'check'\\?" help chek)
  expect(not-map 2 "unknown subcommand 'hepl'; did you mean 'help'\\?" hepl)

elseif(CASE STREQUAL "nearest-option")
  expect(tolerence 2
         "^skateproof certify: unknown option '--tolerence'; did you mean '--tolerance'\\? \\(skateproof help certify\\)\n$"
         certify "${_paper}" --tolerence 0.01)
  expect(equals-form 2 "unknown option '--threds'; did you mean '--threads'\\?"
         table "${ROOT}/data/grids/small.toml" --threds=2)
  expect(far 2 "^skateproof check: unknown option '--zzzzzzzzzz' \\(skateproof help check\\)\n$"
         check "${_paper}" --zzzzzzzzzz)

elseif(CASE STREQUAL "output-paths")
  expect(junit 2 "^missing/dir/j.xml: --junit: the folder missing/dir does not exist\n$"
         check --certify "${_paper}" --junit missing/dir/j.xml)
  expect(json 2 "^missing/dir/j.json: --json: the folder missing/dir does not exist\n$"
         check --certify "${_paper}" --json missing/dir/j.json)
  expect(certificate 2 "^missing/dir/x.cert: --certificate: the folder missing/dir does not exist\n$"
         certify "${_paper}" --no-constants --certificate missing/dir/x.cert)
  file(MAKE_DIRECTORY "${WORK}/a-folder")
  expect(junit-folder 2 "^a-folder: --junit: is a directory" check --certify "${_paper}" --junit a-folder)
  if(EXISTS "${WORK}/missing")
    set(_failures "${_failures}\noutput-paths: a refused path was created")
  endif()

elseif(CASE STREQUAL "default-outputs")
  expect(export-coq 0 "^wrote out/coq/paper-section5 \\(4 cases\\)\n$" export-coq "${_paper}")
  expect(simulate 0 "wrote out/sim/paper-section5 \\(timeseries.csv, summary.txt, summary.json\\)\n$"
         simulate "${_scen}" --t-end 1 --no-plots)
  expect(map 0 "^out/maps/small.csv: " map "${ROOT}/data/slices/small.toml" --no-plots)
  expect(table 0 "^out/tables/small.[{]csv,md[}]: " table "${ROOT}/data/grids/small.toml")
  expect(certificate 0 "wrote c.cert \\(certificate, 4 cases\\)\n$"
         certify "${_paper}" --no-constants --certificate c.cert)
  file(GLOB _top RELATIVE "${WORK}" "${WORK}/*")
  if(NOT _top STREQUAL "c.cert;out")
    set(_failures "${_failures}\ndefault-outputs: the folder holds '${_top}', want c.cert and out/")
  endif()
  foreach(f out/coq/paper-section5/Params.v out/sim/paper-section5/summary.json
            out/maps/small.csv out/tables/small.csv out/tables/small.md)
    if(NOT EXISTS "${WORK}/${f}")
      set(_failures "${_failures}\ndefault-outputs: ${f} was not written")
    endif()
  endforeach()

elseif(CASE STREQUAL "check-summary")
  set(EXPECT_MANY_LINES ON)  # the verdicts go to stdout, the bad input's line to stderr
  file(WRITE "${WORK}/malformed.toml" "[plant\n")
  expect(mixed 2 "malformed.toml: \\(file\\): TOML syntax error"
         check --certify "${_paper}" "${ROOT}/data/params/invalid/sign-change.toml" malformed.toml
         --json summary.json)
  if(NOT _last_out MATCHES "^[^\n]*paper-section5.toml: ok: [^\n]*\n[^\n]*sign-change.toml: FAIL: [^\n]*\n1 ok, 1 FAIL, 0 undecided, 1 bad input\n$")
    set(_failures "${_failures}\ncheck-summary: stdout is not the verdicts, then the counts: '${_last_out}'")
  endif()
  file(READ "${WORK}/summary.json" _j)
  string(JSON _n LENGTH "${_j}" files)
  string(JSON _v1 GET "${_j}" files 1 verdict)
  string(JSON _e GET "${_j}" exit)
  string(JSON _ok GET "${_j}" ok)
  string(JSON _bad GET "${_j}" bad_input)
  if(NOT _n EQUAL 3 OR NOT _v1 STREQUAL "FAIL" OR NOT _e EQUAL 2 OR NOT _ok EQUAL 1
     OR NOT _bad EQUAL 1)
    set(_failures "${_failures}\ncheck-summary: summary.json says ${_n} files, verdict ${_v1}, exit ${_e}, ok ${_ok}, bad ${_bad}")
  endif()

elseif(CASE STREQUAL "wrong-kind")
  expect(simulate-params 2
         "^[^\n]*paper-section5.toml: \\(file\\): this is a parameter set \\(docs/formats.md#parameter-set\\), not a scenario \\(docs/formats.md#scenario\\)\n$"
         simulate "${_paper}")
  expect(bounds-chart 2
         "^[^\n]*references/paper-section5.toml: \\(file\\): this is a reference chart \\(docs/formats.md#reference-chart\\), not a bounds reference \\(docs/formats.md#bounds-reference\\)\n$"
         bounds "${_paper}" --reference "${ROOT}/data/references/paper-section5.toml")
  expect(certify-scenario 2 "this is a scenario \\(docs/formats.md#scenario\\), not a parameter set"
         certify "${_scen}")
  expect(montecarlo-grid 2 "this is a grid \\(docs/formats.md#grid\\), not a campaign"
         montecarlo "${ROOT}/data/grids/small.toml")
  if(EXISTS "${WORK}/out")
    set(_failures "${_failures}\nwrong-kind: a refused command wrote out/")
  endif()

elseif(CASE STREQUAL "control-mu")
  expect(mu 0 "\"mode\": [{]\n    \"eps1\": 0.15,\n    \"eps3\": 0.8,\n    \"mu\": 1\n  [}]"
         control "${_scen}" --state "${ROOT}/data/examples/state.json")

elseif(CASE STREQUAL "simulate-t-end")
  expect(t-end 0
         "t in \\[0, 6\\].*chart breakpoints 1, .*\n\\[  0.0,   5.0\\)  [^\n]*\n\\[  5.0,   6.0\\]  [^\n]*\nmax[|]psi[|]"
         simulate "${_scen}" --t-end 6 --no-plots --out sim)
  if(_last_out MATCHES "\\[  5.0,   9.0\\)|\\[  9.0")
    set(_failures "${_failures}\nsimulate-t-end: a phase past t = 6 is reported")
  endif()
  file(READ "${WORK}/sim/summary.json" _j)
  string(JSON _tr GET "${_j}" t_reached)
  string(JSON _np LENGTH "${_j}" phases)
  string(JSON _w GET "${_j}" phases 1 whole_piece)
  string(JSON _b GET "${_j}" chart_breakpoints)
  if(NOT _tr EQUAL 6 OR NOT _np EQUAL 2 OR NOT _w STREQUAL "OFF" OR NOT _b EQUAL 1)
    set(_failures "${_failures}\nsimulate-t-end: summary.json t_reached ${_tr}, ${_np} phases, whole ${_w}, breakpoints ${_b}")
  endif()

else()
  message(FATAL_ERROR "cli_grammar.cmake: unknown CASE '${CASE}'")
endif()

if(_failures)
  message(FATAL_ERROR "${CASE}:${_failures}")
endif()
message("${CASE}: as the grammar says")
