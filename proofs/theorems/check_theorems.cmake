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
set(_allowed
    ClassicalDedekindReals.sig_forall_dec
    ClassicalDedekindReals.sig_not_dec
    FunctionalExtensionality.functional_extensionality_dep
    Classical_Prop.classic)
set(_dir ${WORK}/theorems)

if(MODE STREQUAL "check")
  # Nothing may be assumed in the development itself.
  file(GLOB _vs ${THEOREMS}/*.v)
  foreach(_v ${_vs})
    file(STRINGS ${_v} _bad REGEX
         "(^|[^A-Za-z_])(Admitted|admit)([^A-Za-z_]|$)|^[ \t]*(Axiom|Axioms|Parameter|Parameters|Conjecture)[ \t]")
    if(_bad)
      message(FATAL_ERROR "${_v}: assumes something: ${_bad}")
    endif()
  endforeach()
  file(REMOVE_RECURSE ${WORK})
  file(MAKE_DIRECTORY ${WORK}/coq/paper-section5)
  file(COPY ${DEFS}/Skateproof.v DESTINATION ${WORK}/coq/paper-section5)
  # The per-set script copies ${SRC} into ${WORK} and runs coq_makefile and make there (its -j2
  # changes nothing: Skateproof.v, Region.v, Assumptions.v form a chain).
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
  # One header per `Print Assumptions`: "Axioms:" or "Closed under the global context".
  string(REGEX MATCHALL "(^|\n)(Axioms:|Closed under the global context)" _headers "${_out}")
  list(LENGTH _headers _nheaders)
  if(NOT _nheaders EQUAL _nprints)
    message(FATAL_ERROR "expected ${_nprints} Print Assumptions results, found ${_nheaders}")
  endif()
  # Within an "Axioms:" block, a line starting in column 0 names an assumption
  # ("name : type" or "name" with its type on the next, indented, line).
  string(REPLACE ";" "\\;" _out "${_out}")
  string(REPLACE "\n" ";" _lines "${_out}")
  set(_in FALSE)
  set(_seen "")
  set(_bad "")
  foreach(_l IN LISTS _lines)
    if(_l MATCHES "^Axioms:")
      set(_in TRUE)
    elseif(_l MATCHES "^(Closed under|COQC|COQDEP|make)")
      set(_in FALSE)
    elseif(_in AND _l MATCHES "^([^ \t:][^ \t:]*)( :|$)")
      set(_name ${CMAKE_MATCH_1})
      list(FIND _allowed ${_name} _i)
      if(_i LESS 0)
        list(APPEND _bad ${_name})
      else()
        list(APPEND _seen ${_name})
      endif()
    elseif(_in AND _l MATCHES "^[^ \t]")
      list(APPEND _bad "unparsed line: ${_l}")
    endif()
  endforeach()
  if(_bad)
    list(REMOVE_DUPLICATES _bad)
    message(FATAL_ERROR "assumptions outside Coq's classical reals: ${_bad}")
  endif()
  list(REMOVE_DUPLICATES _seen)
  message(STATUS "only the axioms of Coq's classical reals: ${_seen}")
else()
  message(FATAL_ERROR "MODE must be check or assumptions")
endif()
