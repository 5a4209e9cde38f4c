# The `skateproof` program: one thin cmd_<name>.cpp per subcommand.
file(GLOB SKATEPROOF_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(skateproof main.cpp command.cpp distributed.cpp progress.cpp ${SKATEPROOF_CMD_SOURCES})
target_compile_definitions(skateproof PRIVATE SKATEPROOF_VERSION="${PROJECT_VERSION}")
target_link_libraries(skateproof PRIVATE
  skateproof::certify skateproof::appendix skateproof::checker skateproof::gate skateproof::coq skateproof::sim
  skateproof::campaign skateproof::io skateproof::dist TBB::tbb nlohmann_json::nlohmann_json)
install(TARGETS skateproof RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
