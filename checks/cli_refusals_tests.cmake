# Refusals that once were successes (issue 25), one CTest test per case of cli_refusals.cmake.
foreach(_case export-coq-verdict export-coq-cases params-validated det-hxi-underflow numeric-options
              table-repeated-mu)
  add_test(NAME cli:${_case}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/refusals/${_case} -DCASE=${_case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_refusals.cmake)
  set_tests_properties(cli:${_case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
# One command-line grammar (issue 27), one CTest test per case of cli_grammar.cmake.
foreach(_case no-plots help nearest-option output-paths default-outputs check-summary wrong-kind
              control-mu simulate-t-end)
  add_test(NAME cli:grammar:${_case}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/grammar/${_case} -DCASE=${_case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_grammar.cmake)
  set_tests_properties(cli:grammar:${_case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
