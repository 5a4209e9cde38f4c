# tests/scalar/interval_fold_test.cpp rebuilt as a consumer of the installed package, with only
# what skateproof::scalar hands on: the unsound constant fold it documents must be gone there.
# A second copy, with -fno-rounding-math after the package's flags as in tests/scalar, shows
# that this compiler does fold without them, so the first check is not vacuous.
cmake_minimum_required(VERSION 3.25)
project(skateproof_fold_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)  # the fold needs the optimiser
endif()
set(SKATEPROOF_TESTS_DIR "" CACHE PATH "the project's tests/ folder")
find_package(skateproof 0.1 CONFIG REQUIRED)
find_package(Catch2 2.13 REQUIRED)

add_library(catch_main STATIC ${SKATEPROOF_TESTS_DIR}/support/catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)

add_executable(interval_fold_test ${SKATEPROOF_TESTS_DIR}/scalar/interval_fold_test.cpp)
target_link_libraries(interval_fold_test PRIVATE skateproof::scalar catch_main)
target_compile_definitions(interval_fold_test PRIVATE SKATEPROOF_FOLD_TEST_EXPECT_SOUND)

# Source-file options come after the usage requirements on the command line, so this
# -fno-rounding-math wins over the package's -frounding-math (one source, one set of
# properties per directory: hence the copy).
configure_file(${SKATEPROOF_TESTS_DIR}/scalar/interval_fold_test.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/interval_fold_without_flags.cpp COPYONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/interval_fold_without_flags.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-rounding-math)
add_executable(interval_fold_without_flags
               ${CMAKE_CURRENT_BINARY_DIR}/interval_fold_without_flags.cpp)
target_link_libraries(interval_fold_without_flags PRIVATE skateproof::scalar catch_main)
