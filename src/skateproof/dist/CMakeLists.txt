# The MPI transport (transport.hpp, docs/mpi.md): bytes between ranks, knowing no type of the
# paper; MPI, or the one-process stub when built without it. Only the program and bench_mpi use
# it, so it is not installed: the installed library needs no MPI (and its target has no
# skateproof_ prefix, which the package's pkg-config walk collects).
if(SKATEPROOF_MPI)
  add_library(dist_transport STATIC transport_mpi.cpp)
  # oneTBB: a worker's task arena (one unit at a time per thread, transport.hpp).
  target_link_libraries(dist_transport PUBLIC MPI::MPI_C PRIVATE TBB::tbb)
  # The C API only: mpi.h would otherwise pull in OpenMPI's deprecated C++ bindings.
  target_compile_definitions(dist_transport PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
else()
  add_library(dist_transport STATIC transport_none.cpp)
endif()
target_include_directories(dist_transport PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(dist_transport INTERFACE cxx_std_20)
add_library(skateproof::dist ALIAS dist_transport)
