# One target per layer (skateproof::<layer>); each links only what it needs.
# The layer's own CMakeLists.txt defines it; a layer not yet written is skipped.
# skateproof_layer(NAME [SOURCES ...] [DEPS ...]) builds a layer library: INTERFACE when
# it has no sources.
function(skateproof_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  set(tgt skateproof_${name})
  if(L_SOURCES)
    add_library(${tgt} STATIC ${L_SOURCES})
    target_link_libraries(${tgt} PUBLIC ${L_DEPS})
    target_include_directories(${tgt} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/skateproof>)
    set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(${tgt} INTERFACE)
    target_link_libraries(${tgt} INTERFACE ${L_DEPS})
    target_include_directories(${tgt} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/skateproof>)
    set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${name})
  endif()
  target_compile_features(${tgt} INTERFACE cxx_std_20)
  add_library(skateproof::${name} ALIAS ${tgt})
  install(TARGETS ${tgt} EXPORT skateproofTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

foreach(layer scalar lie transverse model reference control certify checker sim io cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
