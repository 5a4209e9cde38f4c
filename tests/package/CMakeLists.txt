# The installed package from a consumer's side (docs/package.md): this build installed into a
# fresh prefix, examples/ and the fold test built against it as separate projects and run, one
# example built through pkg-config alone (consumer_test.cmake).
# It compiles C++ (4 to 5.5 minutes on two loaded cores), hence `slow`. Sanitizer and fuzz
# builds do not register it: their archives need the sanitizer runtimes, which a plain
# consumer does not link.
if(SKATEPROOF_SANITIZE OR SKATEPROOF_FUZZ)
  return()
endif()
set(_build_type ${CMAKE_BUILD_TYPE})
if(NOT _build_type)
  set(_build_type RelWithDebInfo)
endif()
add_test(NAME package:consumer
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DCXX=${CMAKE_CXX_COMPILER}
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DBUILD_TYPE=${_build_type}
                 -DCONFIG=$<CONFIG>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package:consumer PROPERTIES LABELS "package;slow" TIMEOUT 1200)
