# The library, one target per layer (skateproof::<layer>), each linking only what it needs.
# Dependencies run one way (docs/architecture.md):
#   io, dist (domain-free: formats and files; the MPI transport)
#   scalar -> lie -> bnb -> transverse -> model -> reference -> control   the paper's objects;
#                                                                    bnb: branch and bound, paver
#   certify, appendix, checker, gate, coq, sim                         what is done with them
#   campaign                                                           runs against the bounds
#   cli                                                                the `skateproof` program
#   python                                                             the module (pybind11)
# skateproof_layer(NAME [SOURCES ...] [DEPS ...]) builds a layer library: INTERFACE when it has
# no sources. Includes read "skateproof/<layer>/<file>.hpp".
function(skateproof_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  set(tgt skateproof_${name})
  if(L_SOURCES)
    add_library(${tgt} STATIC ${L_SOURCES})
    target_link_libraries(${tgt} PUBLIC ${L_DEPS})
    target_include_directories(${tgt} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(${tgt} INTERFACE)
    target_link_libraries(${tgt} INTERFACE ${L_DEPS})
    target_include_directories(${tgt} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${name})
  endif()
  target_compile_features(${tgt} INTERFACE cxx_std_20)
  add_library(skateproof::${name} ALIAS ${tgt})
  install(TARGETS ${tgt} EXPORT skateproofTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

foreach(layer io dist scalar lie bnb transverse model reference control certify appendix checker gate coq sim
              validated campaign design cli)
  add_subdirectory(skateproof/${layer})
endforeach()
if(SKATEPROOF_PYTHON)
  add_subdirectory(skateproof/python)  # the module, above the program's libraries it links
endif()
if(SKATEPROOF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
