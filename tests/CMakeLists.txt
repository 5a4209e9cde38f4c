# Catch2 tests, one executable per layer folder, registered with CTest.
add_library(skateproof_catch_main STATIC support/catch_main.cpp)
target_link_libraries(skateproof_catch_main PUBLIC Catch2::Catch2)
target_include_directories(skateproof_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# skateproof_test(NAME SOURCES ... LIBS ... [LABELS ...]) adds one test executable.
function(skateproof_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE skateproof_catch_main ${T_LIBS})
  # Test cases tagged [slow] (over ~10 s) get the label slow, which the sanitizer pass skips.
  # One label per test, the names joined by "_" (e.g. certify_interval_slow): catch_discover_tests
  # flattens a list into its PROPERTIES, which lost every label after the first. `ctest -L`
  # and `-LE` match labels as regular expressions, so -L interval and -LE slow still select.
  list(JOIN T_LABELS "_" _label)
  catch_discover_tests(${name} TEST_SPEC "~[slow]" TEST_PREFIX "${name}:"
                       PROPERTIES LABELS "${_label}")
  # The [slow] pass only where a source has a [slow] case: on an executable without one,
  # Catch2's discovery warns "contains no tests", which reads as a broken build.
  set(_has_slow OFF)
  foreach(src IN LISTS T_SOURCES)
    file(STRINGS "${src}" _slow_lines REGEX "\\[slow\\]")
    if(_slow_lines)
      set(_has_slow ON)
    endif()
  endforeach()
  if(_has_slow)
    catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_PREFIX "${name}:"
                         PROPERTIES LABELS "${_label}_slow")
  endif()
endfunction()

foreach(layer io dist scalar lie bnb transverse model reference control certify appendix checker coq sim validated
              campaign design cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
add_subdirectory(fuzz)
if(SKATEPROOF_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(package)
