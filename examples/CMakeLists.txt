# Small programs against the installed skateproof package, built as their own project:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=P && cmake --build build-examples
# (P as given to `cmake --install BUILD --prefix P`; README.md). Nothing here sets
# -frounding-math or -ffp-contract=off: they arrive with skateproof::scalar (and CGAL), which
# is the point of a package that is safe to embed.
cmake_minimum_required(VERSION 3.25)
project(skateproof_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)

find_package(skateproof 0.1 CONFIG REQUIRED)

# Hypotheses 1-2 of Prop. 4.1 for a parameter set: verdict and proven margin.
add_executable(certify_params certify_params.cpp)
target_link_libraries(certify_params PRIVATE skateproof::certify skateproof::io)

# The controller of Secs. IV-V at the initial state of a scenario.
add_executable(control_at_state control_at_state.cpp)
target_link_libraries(control_at_state PRIVATE skateproof::sim skateproof::io)

# A certificate checked by the independent checker (Arb + CGAL, no code shared with certify).
add_executable(verify_certificate verify_certificate.cpp)
target_link_libraries(verify_certificate PRIVATE skateproof::checker skateproof::io)
