# cmake -DEXE=<skateproof> -DROOT=<repo> -DWORK=<scratch dir> [-DREADME=<file>] [-DNAME=<shown>]
#       [-DLINK_DIR=<dir>] [-DALLOW_NONE=ON] [-DMUST_FAIL=ON] -P readme.cmake
# Runs every command block of README.md (or of the Markdown file README: docs/*.md,
# proofs/README.md, data/*/README.md, examples/README.md have a test each, doc:<file>) and
# compares what it prints with the file's text. Messages name the file as NAME (default: its
# path below ROOT); links are resolved from LINK_DIR (default: the file's folder); ALLOW_NONE
# lets a file have no command block (a doc of formats), every other rule is the same.
#
# A fenced block whose lines start with "$ " is a command block: each "$ " line is a command,
# the lines after it up to the next "$ " line (or the fence) are its expected output, stdout and
# stderr merged in the order they are written. A command ending in "# exit N" must exit with
# N, every other with 0. A block directly preceded by a line
#   <!-- readme-test: skip (reason) -->
# is not run. A ```sh/```console/```bash block without "$ " lines that is not skipped is an
# error, so no command block escapes the test by its spelling. Every Markdown link must name a
# file of the repository (or be a URL).
#
# Commands are the README's own text, run by `bash -c` (never user input) one after the other
# in a scratch copy of the repository (WORK/repo; build folders, .git and out/ are not copied),
# with `skateproof` on PATH (WORK/bin/skateproof -> EXE), so nothing the README runs can change
# the tree it is tested from. Only timings are masked, on both sides, before comparing:
#   "0.277 s]" -> "<T> s]" ("s;" too)     "in 1.36 s" -> "in <T> s"     ", 1.62 s" at a line's end -> ", <T> s"
#   "118.3 sets/s" -> "<R> sets/s" (any word/s)     "\"seconds\": 0.51" -> "\"seconds\": <T>"
# and the progress lines some commands write to stderr after a second of work are dropped
# (drop_progress below): their presence is itself a timing.
#
# MUST_FAIL=ON: the fixture that proves the test can fail. A copy of README with the first
# expected output line of its first command block altered must make this script fail, and the
# refusal must quote the altered line; the copy's run stops at its first difference.
cmake_minimum_required(VERSION 3.25)
foreach(v EXE ROOT WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "readme.cmake: -D${v}=... is required")
  endif()
endforeach()
if(NOT DEFINED README)
  set(README "${ROOT}/README.md")
endif()
if(NOT DEFINED NAME)
  file(RELATIVE_PATH NAME "${ROOT}" "${README}")
endif()
if(NOT DEFINED LINK_DIR)
  get_filename_component(LINK_DIR "${README}" DIRECTORY)
endif()

# CMake lists split on ';' and treat '[' ']' specially: carry the text with those three
# characters replaced by control characters, restored before any use.
string(ASCII 1 _SC)
string(ASCII 2 _LB)
string(ASCII 3 _RB)
# recode(out text A B C D E F): A -> B, C -> D, E -> F, in that order.
function(recode out text)
  foreach(i 2 4 6)
    math(EXPR j "${i} + 1")
    string(REPLACE "${ARGV${i}}" "${ARGV${j}}" text "${text}")
  endforeach()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
function(encode out text)
  recode(text "${text}" ";" "${_SC}" "[" "${_LB}" "]" "${_RB}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
function(decode out text)
  recode(text "${text}" "${_SC}" ";" "${_LB}" "[" "${_RB}" "]")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Timings only (see the header); applied to decoded text.
function(mask out text)
  string(REGEX REPLACE "[0-9][0-9.e+-]* s([];])" "<T> s\\1" text "${text}")
  string(REGEX REPLACE "in [0-9][0-9.e+-]* s" "in <T> s" text "${text}")
  string(REGEX REPLACE ", [0-9][0-9.e+-]* s(\n|$)" ", <T> s\\1" text "${text}")
  string(REGEX REPLACE "[0-9][0-9.e+-]* ([a-z]+)/s" "<R> \\1/s" text "${text}")
  string(REGEX REPLACE "\"seconds\": [0-9][0-9.e+-]*" "\"seconds\": <T>" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Progress lines go to stderr only once some work has run for a second or so: whether they
# appear is a matter of timing, so they are dropped from the output (and the README shows none).
function(drop_progress out text)
  encode(text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  list(FILTER lines EXCLUDE REGEX "^certify: [0-9]+/[0-9]+ cases done, [0-9.]+ s$")
  list(FILTER lines EXCLUDE REGEX
       "^${_LB}#* *${_RB} [0-9]+/[0-9]+ (runs|sets|cells of depth [0-9]+), [0-9]+ s elapsed, ETA [0-9]+ s$")
  list(JOIN lines "\n" text)
  decode(text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

if(MUST_FAIL)
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}")
  file(READ "${README}" _text)
  # The first output line after the first "$ " command inside a fence.
  string(REGEX MATCH "\n```[a-z]*\n\\$ [^\n]*\n[^\n$`][^\n]*\n" _first "${_text}")
  if(_first STREQUAL "")
    message(FATAL_ERROR "MUST_FAIL: no command block with output in ${README}")
  endif()
  string(REGEX REPLACE "\n$" " (altered)\n" _altered "${_first}")
  string(FIND "${_text}" "${_first}" _at)
  string(LENGTH "${_first}" _len)
  string(SUBSTRING "${_text}" 0 ${_at} _head)
  math(EXPR _tail_at "${_at} + ${_len}")
  string(SUBSTRING "${_text}" ${_tail_at} -1 _tail)
  file(WRITE "${WORK}/README-altered.md" "${_head}${_altered}${_tail}")
  get_filename_component(_link_dir "${README}" DIRECTORY)
  execute_process(COMMAND "${CMAKE_COMMAND}" -DEXE=${EXE} -DROOT=${ROOT} -DWORK=${WORK}/run
                          -DREADME=${WORK}/README-altered.md -DSTOP_AT_FIRST=ON -DNAME=${NAME}
                          -DLINK_DIR=${_link_dir}
                          -P "${CMAKE_CURRENT_LIST_FILE}"
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  message("${_out}")
  if(_rc EQUAL 0 OR NOT _out MATCHES "README: [^\n]* \\(altered\\)\n")
    message(FATAL_ERROR "MUST_FAIL: the altered README was accepted (exit ${_rc})")
  endif()
  message("MUST_FAIL: the altered README was refused, as it must be")
  return()
endif()

# The scratch repository and the program on PATH, made before the first command runs (a doc
# without commands needs neither).
file(REMOVE_RECURSE "${WORK}")
set(_path "${WORK}/bin:$ENV{PATH}")
set(_repo_made OFF)
macro(make_repo)
  if(NOT _repo_made)
    set(_repo_made ON)
    file(MAKE_DIRECTORY "${WORK}/repo" "${WORK}/bin")
    file(GLOB _top RELATIVE "${ROOT}" "${ROOT}/*" "${ROOT}/.[a-z]*")
    foreach(e IN LISTS _top)
      if(e MATCHES "^(build.*|\\.git|out)$")
        continue()
      endif()
      file(COPY "${ROOT}/${e}" DESTINATION "${WORK}/repo")
    endforeach()
    file(CREATE_LINK "${EXE}" "${WORK}/bin/skateproof" SYMBOLIC)
  endif()
endmacro()

file(READ "${README}" _text)
set(_failures 0)
# The file points only inside the repository: every Markdown link is a URL or a path, from
# the file's folder, that exists below ROOT, never absolute or outside it.
string(REGEX MATCHALL "\\]\\([^)]+\\)" _links "${_text}")
foreach(_l IN LISTS _links)
  string(REGEX REPLACE "^\\]\\(([^)#]*).*$" "\\1" _t "${_l}")
  if(_t MATCHES "^https?:" OR _t STREQUAL "")
    continue()
  endif()
  get_filename_component(_abs "${_t}" ABSOLUTE BASE_DIR "${LINK_DIR}")
  string(FIND "${_abs}/" "${ROOT}/" _inside)
  if(_t MATCHES "^/" OR NOT _inside EQUAL 0 OR NOT EXISTS "${_abs}")
    math(EXPR _failures "${_failures} + 1")
    message("FAIL  ${NAME}: the link ${_t} does not name a file of the repository")
  endif()
endforeach()
encode(_text "${_text}")
string(REPLACE "\n" ";" _lines "${_text}")

set(_in_fence OFF)
set(_skip OFF)
set(_prev "")
set(_lineno 0)
set(_blocks 0)
set(_commands 0)
set(_cmd "")

# Runs the pending command (_cmd, from README line _cmd_line) and compares with _expected.
macro(finish_command)
  if(NOT _cmd STREQUAL "")
    decode(_c "${_cmd}")
    decode(_e "${_expected}")
    set(_want_rc 0)
    if(_c MATCHES "# exit ([0-9]+)[^\n]*$")
      set(_want_rc ${CMAKE_MATCH_1})
    endif()
    make_repo()
    execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PATH=${_path}" LC_ALL=C.UTF-8
                            bash --noprofile --norc -c "${_c}"
                    WORKING_DIRECTORY "${WORK}/repo"
                    RESULT_VARIABLE _rc OUTPUT_VARIABLE _got ERROR_VARIABLE _got)
    string(REGEX REPLACE "\n$" "" _got "${_got}")
    drop_progress(_got "${_got}")
    mask(_gm "${_got}")
    mask(_em "${_e}")
    math(EXPR _commands "${_commands} + 1")
    set(_bad "")
    if(NOT _rc STREQUAL "${_want_rc}")
      set(_bad "exit ${_rc}, README says ${_want_rc}")
    endif()
    if(NOT _gm STREQUAL _em)
      # The first line that differs, for the message.
      encode(_gml "${_gm}")
      encode(_eml "${_em}")
      string(REPLACE "\n" ";" _gml "${_gml}")
      string(REPLACE "\n" ";" _eml "${_eml}")
      list(LENGTH _gml _ng)
      list(LENGTH _eml _ne)
      set(_k 0)
      set(_dg "(end of output)")
      set(_de "(end of README block)")
      while(TRUE)
        if(_k LESS _ng)
          list(GET _gml ${_k} _lg)
        else()
          set(_lg "(end of output)")
        endif()
        if(_k LESS _ne)
          list(GET _eml ${_k} _le)
        else()
          set(_le "(end of README block)")
        endif()
        if(NOT _lg STREQUAL _le)
          decode(_dg "${_lg}")
          decode(_de "${_le}")
          break()
        endif()
        math(EXPR _k "${_k} + 1")
      endwhile()
      math(EXPR _at "${_cmd_line} + ${_k} + 1")
      if(NOT _bad STREQUAL "")
        string(APPEND _bad "; ")
      endif()
      string(APPEND _bad "output differs from README at line ${_at}:\n  README: ${_de}\n  output: ${_dg}")
    endif()
    if(_bad STREQUAL "")
      message("ok    ${NAME}:${_cmd_line}: ${_c}")
    else()
      math(EXPR _failures "${_failures} + 1")
      message("FAIL  ${NAME}:${_cmd_line}: ${_c}\n  ${_bad}\n  --- whole output (masked) ---\n${_gm}\n  ---")
      if(STOP_AT_FIRST)
        message(FATAL_ERROR "${NAME}:${_cmd_line}: the output differs from ${NAME}")
      endif()
    endif()
    set(_cmd "")
  endif()
endmacro()

foreach(l IN LISTS _lines)
  math(EXPR _lineno "${_lineno} + 1")
  if(NOT _in_fence)
    if(l MATCHES "^```")
      set(_in_fence ON)
      set(_block_has_cmd OFF)
      set(_block_lang "")
      if(l MATCHES "^```([a-z]+)")
        set(_block_lang "${CMAKE_MATCH_1}")
      endif()
      set(_block_line ${_lineno})
      set(_skip OFF)
      if(_prev MATCHES "^<!-- readme-test: skip \\(.+\\) -->$")
        set(_skip ON)
      endif()
    endif()
    set(_prev "${l}")
    continue()
  endif()
  # Inside a fence.
  if(l MATCHES "^```$")
    if(NOT _skip)
      finish_command()
      if(NOT _block_has_cmd AND _block_lang MATCHES "^(sh|console|bash|shell)$")
        math(EXPR _failures "${_failures} + 1")
        message("FAIL  ${NAME}:${_block_line}: a ```${_block_lang} block without \"$ \" lines "
                "and without a readme-test skip line")
      endif()
      if(_block_has_cmd)
        math(EXPR _blocks "${_blocks} + 1")
      endif()
    endif()
    set(_in_fence OFF)
    set(_prev "${l}")
    continue()
  endif()
  if(_skip)
    continue()
  endif()
  if(l MATCHES "^\\$ ")
    finish_command()
    set(_block_has_cmd ON)
    string(SUBSTRING "${l}" 2 -1 _cmd)
    set(_cmd_line ${_lineno})
    set(_expected "")
    set(_first_out ON)
  elseif(NOT _cmd STREQUAL "")
    if(_first_out)
      set(_expected "${l}")
      set(_first_out OFF)
    else()
      string(APPEND _expected "\n${l}")
    endif()
  endif()
endforeach()
if(_in_fence)
  message(FATAL_ERROR "${NAME}: a fence opened at line ${_block_line} is never closed")
endif()

message("${NAME} test: ${_commands} commands in ${_blocks} blocks, ${_failures} differ from ${NAME}")
if(_failures GREATER 0 OR (_commands EQUAL 0 AND NOT ALLOW_NONE))
  message(FATAL_ERROR "${NAME} test: ${_failures} command(s) or link(s) differ from ${NAME} (see above)")
endif()
