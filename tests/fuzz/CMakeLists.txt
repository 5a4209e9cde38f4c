# Fuzz targets, one per untrusted input (docs/fuzzing.md). Each <target>.cpp defines
# LLVMFuzzerTestOneInput. With SKATEPROOF_FUZZ (clang) it links libFuzzer: fuzz_<target>. In every
# build it also links replay_main.cpp: fuzz_replay_<target>, which CTest runs over
# regressions/<target>/ and corpus/<target>/, so regressions are checked without clang.
set(SKATEPROOF_FUZZ_TARGETS certificate params grid slice scenario campaign bounds control_state
    records checker_params)

add_library(skateproof_fuzz_support STATIC harness.cpp cert_model.cpp oracle.cpp)
target_include_directories(skateproof_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(skateproof_fuzz_support PRIVATE
  SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(skateproof_fuzz_support PUBLIC skateproof::io Boost::boost
                      PkgConfig::MPFR PkgConfig::GMP gmpxx)

set(_libs_certificate skateproof::checker)
set(_libs_params skateproof::model)
set(_libs_grid skateproof::model)
set(_libs_slice cli_map)
set(_libs_scenario skateproof::sim)
set(_libs_campaign skateproof::campaign)
set(_libs_bounds skateproof::appendix)
set(_libs_control_state skateproof::sim)
set(_libs_records skateproof::campaign)
set(_libs_checker_params skateproof::checker)

foreach(t ${SKATEPROOF_FUZZ_TARGETS})
  add_executable(fuzz_replay_${t} ${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${t} PRIVATE skateproof_fuzz_support ${_libs_${t}})
  add_test(NAME fuzz_replay:${t}
           COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz_replay:${t} PROPERTIES LABELS fuzz)
  if(SKATEPROOF_FUZZ)
    set(_extra)
    if(t STREQUAL "certificate")
      set(_extra certificate_mutator.cpp)
    endif()
    add_executable(fuzz_${t} ${t}.cpp ${_extra})
    target_link_libraries(fuzz_${t} PRIVATE skateproof_fuzz_support ${_libs_${t}})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

skateproof_test(fuzz_oracle_test SOURCES oracle_test.cpp
                LIBS skateproof_fuzz_support skateproof::checker LABELS fuzz)
target_compile_definitions(fuzz_oracle_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

skateproof_test(fuzz_limits_test SOURCES limits_test.cpp
                LIBS skateproof_fuzz_support skateproof::checker skateproof::campaign LABELS fuzz)
target_compile_definitions(fuzz_limits_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
