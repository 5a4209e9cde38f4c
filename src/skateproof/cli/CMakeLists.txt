# The `skateproof` program: one thin cmd_<name>.cpp per subcommand.
file(GLOB SKATEPROOF_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The map's files outside the proof rooms: the slice reader (TOML) and the CSV, the gnuplot
# script and their writing; and the input-kind check of every reader (file_kind.hpp). A library of its own so that the tests, bench_map and the slice
# fuzzer link it too; not a layer and not installed (no skateproof_ prefix).
add_library(cli_map STATIC slice_file.cpp map_output.cpp file_kind.cpp)
target_link_libraries(cli_map PUBLIC skateproof::certify skateproof::io)
target_include_directories(cli_map PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The JSON of `certify --json` and `bounds --json`: a library of its own (like cli_map) so that
# the Python module (src/skateproof/python) prints the same objects from the same code.
add_library(cli_json STATIC certify_json.cpp bounds_json.cpp)
target_link_libraries(cli_json PUBLIC skateproof::certify skateproof::appendix
                      nlohmann_json::nlohmann_json)
target_include_directories(cli_json PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Both are linked into the Python module, a shared object.
set_target_properties(cli_map cli_json PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_executable(skateproof main.cpp command.cpp distributed.cpp progress.cpp
               ${SKATEPROOF_CMD_SOURCES})
target_compile_definitions(skateproof PRIVATE SKATEPROOF_VERSION="${PROJECT_VERSION}")
target_link_libraries(skateproof PRIVATE
  skateproof::certify skateproof::appendix skateproof::checker skateproof::gate skateproof::coq skateproof::sim
  skateproof::campaign skateproof::design skateproof::io skateproof::dist cli_map cli_json TBB::tbb nlohmann_json::nlohmann_json)
install(TARGETS skateproof RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
