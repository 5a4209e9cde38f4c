# The `skateproof` program: one thin cmd_<name>.cpp per subcommand.
file(GLOB SKATEPROOF_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The transport of distribute.hpp: MPI, or the one-process stub. A library of its own so that
# src/bench/bench_mpi links it too; not a layer and not installed (no skateproof_ prefix, which
# the package's pkg-config walk collects).
if(SKATEPROOF_MPI)
  add_library(cli_distribute STATIC distribute_mpi.cpp)
  target_link_libraries(cli_distribute PUBLIC MPI::MPI_C)
  # The C API only: mpi.h would otherwise pull in OpenMPI's deprecated C++ bindings.
  target_compile_definitions(cli_distribute PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
else()
  add_library(cli_distribute STATIC distribute_none.cpp)
endif()
target_include_directories(cli_distribute PUBLIC ${PROJECT_SOURCE_DIR}/src)
add_executable(skateproof main.cpp command.cpp distributed.cpp progress.cpp bounds_json.cpp
               certify_json.cpp ${SKATEPROOF_CMD_SOURCES})
target_compile_definitions(skateproof PRIVATE SKATEPROOF_VERSION="${PROJECT_VERSION}")
target_link_libraries(skateproof PRIVATE
  skateproof::certify skateproof::appendix skateproof::checker skateproof::gate skateproof::coq skateproof::sim
  skateproof::campaign skateproof::io cli_distribute TBB::tbb nlohmann_json::nlohmann_json)
install(TARGETS skateproof RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
