# Shared by check_coq.cmake (per-set developments) and ../theorems/check_theorems.cmake.
#
# refuse_admitted(<file>...): fails if a Coq source assumes something itself (Admitted, admit,
#   Axiom, Parameter or Conjecture; Section variables are discharged and allowed).
# check_assumptions(<output> <n_prints> <allowed_regex>): `output` is what coqc printed for a
#   file with n_prints `Print Assumptions` commands. Fails unless there are n_prints results and
#   every assumption listed matches allowed_regex (an Admitted lemma or a user Axiom would be
#   listed by its own name, and fail).

# The axioms of Coq's classical reals, which every development here rests on.
set(SKATEPROOF_COQ_REALS_AXIOMS
    "ClassicalDedekindReals\\.sig_forall_dec|ClassicalDedekindReals\\.sig_not_dec|FunctionalExtensionality\\.functional_extensionality_dep|Classical_Prop\\.classic")
# The kernel's primitive 63-bit integers and binary64 floats, whose specifications
# Coq.Interval's computations use (`interval` tactics).
set(SKATEPROOF_COQ_PRIMITIVES "(FloatAxioms|Uint63|PrimFloat|PrimInt63)\\.[A-Za-z0-9_']+")

function(refuse_admitted)
  foreach(_v ${ARGN})
    file(STRINGS ${_v} _bad REGEX
         "(^|[^A-Za-z_])(Admitted|admit)([^A-Za-z_]|$)|^[ \t]*(Axiom|Axioms|Parameter|Parameters|Conjecture)[ \t]")
    if(_bad)
      message(FATAL_ERROR "${_v}: assumes something: ${_bad}")
    endif()
  endforeach()
endfunction()

function(check_assumptions output n_prints allowed)
  # One header per `Print Assumptions`: "Axioms:" or "Closed under the global context".
  string(REGEX MATCHALL "(^|\n)(Axioms:|Closed under the global context)" _headers "${output}")
  list(LENGTH _headers _nheaders)
  if(NOT _nheaders EQUAL n_prints)
    message(FATAL_ERROR "expected ${n_prints} Print Assumptions results, found ${_nheaders}")
  endif()
  # Within an "Axioms:" block, a line starting in column 0 names an assumption
  # ("name : type" or "name" with its type on the next, indented, line).
  string(REPLACE ";" "\\;" output "${output}")
  string(REPLACE "\n" ";" _lines "${output}")
  set(_in FALSE)
  set(_seen "")
  set(_bad "")
  foreach(_l IN LISTS _lines)
    if(_l MATCHES "^Axioms:")
      set(_in TRUE)
    elseif(_l MATCHES "^(Closed under|COQC|COQDEP|COQNATIVE|make|File |Warning)")
      set(_in FALSE)
    elseif(_in AND _l MATCHES "^([^ \t:][^ \t:]*)( :|$)")
      set(_name ${CMAKE_MATCH_1})
      if(_name MATCHES "^(${allowed})$")
        list(APPEND _seen ${_name})
      else()
        list(APPEND _bad ${_name})
      endif()
    elseif(_in AND _l MATCHES "^[^ \t]")
      list(APPEND _bad "unparsed line: ${_l}")
    endif()
  endforeach()
  if(_bad)
    list(REMOVE_DUPLICATES _bad)
    message(FATAL_ERROR "assumptions beyond those allowed: ${_bad}")
  endif()
  list(REMOVE_DUPLICATES _seen)
  list(LENGTH _seen _n)
  message(STATUS "${n_prints} Print Assumptions: only allowed axioms (${_n} distinct)")
endfunction()
