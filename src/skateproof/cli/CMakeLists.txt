# The `skateproof` program: one thin cmd_<name>.cpp per subcommand.
file(GLOB SKATEPROOF_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The map's files outside the proof rooms: the slice reader (TOML) and the CSV, the gnuplot
# script and their writing. A library of its own so that the tests, bench_map and the slice
# fuzzer link it too; not a layer and not installed (no skateproof_ prefix).
add_library(cli_map STATIC slice_file.cpp map_output.cpp)
target_link_libraries(cli_map PUBLIC skateproof::certify skateproof::io)
target_include_directories(cli_map PUBLIC ${PROJECT_SOURCE_DIR}/src)
add_executable(skateproof main.cpp command.cpp distributed.cpp progress.cpp bounds_json.cpp
               certify_json.cpp ${SKATEPROOF_CMD_SOURCES})
target_compile_definitions(skateproof PRIVATE SKATEPROOF_VERSION="${PROJECT_VERSION}")
target_link_libraries(skateproof PRIVATE
  skateproof::certify skateproof::appendix skateproof::checker skateproof::gate skateproof::coq skateproof::sim
  skateproof::campaign skateproof::io skateproof::dist cli_map TBB::tbb nlohmann_json::nlohmann_json)
install(TARGETS skateproof RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
