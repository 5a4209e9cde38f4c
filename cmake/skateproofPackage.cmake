# The installed package (docs/package.md): `cmake --install BUILD --prefix P` gives
#   P/include/skateproof/<layer>/*.hpp            the headers, included as the sources do
#   P/lib/libskateproof_<layer>.a                  one static archive per layer with sources
#   P/lib/cmake/skateproof/                        find_package(skateproof CONFIG): targets
#                                                  skateproof::<layer>, version, FindArb.cmake
#   P/lib/pkgconfig/skateproof.pc                  the same for pkg-config
#   P/bin/skateproof                               the program
# Included by the top-level CMakeLists.txt after the layers exist (the pkg-config link line is
# read from their link lists).
include(CMakePackageConfigHelpers)
set(SKATEPROOF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/skateproof)

install(EXPORT skateproofTargets NAMESPACE skateproof:: DESTINATION ${SKATEPROOF_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/skateproofConfig.cmake.in
  ${PROJECT_BINARY_DIR}/skateproofConfig.cmake
  INSTALL_DESTINATION ${SKATEPROOF_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/skateproofConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/skateproofConfig.cmake
              ${PROJECT_BINARY_DIR}/skateproofConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/FindArb.cmake
        DESTINATION ${SKATEPROOF_INSTALL_CMAKEDIR})

# Headers of the library layers. cli/ is the program and python/ the module, not API. Generated
# headers (the Coq prelude, coq/skateproof_v.inc) live in the build tree and stay private to
# their .cpp.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/skateproof DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN cli EXCLUDE PATTERN python EXCLUDE)

# --- pkg-config ------------------------------------------------------------------------------
# The archives in link order, a layer before the layers it uses, read from the targets' own
# link lists so that a new layer or dependency needs no edit here.
function(_skateproof_visit tgt)
  get_property(seen GLOBAL PROPERTY _SKATEPROOF_PC_SEEN)
  if(tgt IN_LIST seen)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY _SKATEPROOF_PC_SEEN ${tgt})
  get_target_property(type ${tgt} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(deps ${tgt} INTERFACE_LINK_LIBRARIES)
  else()
    get_target_property(deps ${tgt} LINK_LIBRARIES)
  endif()
  foreach(dep IN LISTS deps)
    if(dep MATCHES "^skateproof::" AND TARGET ${dep})
      get_target_property(real ${dep} ALIASED_TARGET)
      _skateproof_visit(${real})
    endif()
  endforeach()
  if(type STREQUAL "STATIC_LIBRARY")
    set_property(GLOBAL APPEND PROPERTY _SKATEPROOF_PC_POSTORDER ${tgt})
  endif()
endfunction()

function(_skateproof_layer_targets dir out)
  get_property(tgts DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  set(found "")
  foreach(t IN LISTS tgts)
    get_target_property(type ${t} TYPE)
    if(t MATCHES "^skateproof_" AND type MATCHES "^(STATIC|INTERFACE)_LIBRARY$")
      list(APPEND found ${t})
    endif()
  endforeach()
  foreach(s IN LISTS subs)
    _skateproof_layer_targets(${s} sub_found)
    list(APPEND found ${sub_found})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# -I / -L for a dependency without a .pc of its own, unless the compiler searches there anyway.
function(_skateproof_pc_dir flag dir implicit out)
  set(r "")
  if(dir AND NOT dir IN_LIST ${implicit})
    set(r "${flag}${dir}")
  endif()
  set(${out} "${r}" PARENT_SCOPE)
endfunction()

_skateproof_layer_targets(${PROJECT_SOURCE_DIR}/src _skateproof_layers)
foreach(t IN LISTS _skateproof_layers)
  _skateproof_visit(${t})
endforeach()
get_property(_skateproof_order GLOBAL PROPERTY _SKATEPROOF_PC_POSTORDER)
list(REVERSE _skateproof_order)
set(SKATEPROOF_PC_LIBS "")
foreach(t IN LISTS _skateproof_order)
  get_target_property(name ${t} OUTPUT_NAME)
  if(NOT name)
    set(name ${t})
  endif()
  string(APPEND SKATEPROOF_PC_LIBS "-l${name} ")
endforeach()

# Dependencies with a .pc, as the CMake config finds them (skateproofConfig.cmake.in).
set(SKATEPROOF_PC_REQUIRES "eigen3 >= 3.4, mpfr, gmp, tbb, tomlplusplus, nlohmann_json >= 3")
# Header-only Boost and CGAL, and Arb/FLINT, have none: their directories, as found here.
set(SKATEPROOF_PC_CFLAGS "")
foreach(dir ${Boost_INCLUDE_DIRS} ${Arb_INCLUDE_DIR} ${FLINT_INCLUDE_DIR})
  _skateproof_pc_dir(-I ${dir} CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES f)
  if(f AND NOT SKATEPROOF_PC_CFLAGS MATCHES "(^| )${f}( |$)")
    string(APPEND SKATEPROOF_PC_CFLAGS "${f} ")
  endif()
endforeach()
foreach(lib ${Arb_LIBRARY} ${FLINT_LIBRARY})
  get_filename_component(d ${lib} DIRECTORY)
  get_filename_component(n ${lib} NAME_WE)
  string(REGEX REPLACE "^lib" "" n ${n})
  _skateproof_pc_dir(-L ${d} CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES f)
  string(APPEND SKATEPROOF_PC_LIBS "${f} -l${n} ")
endforeach()
# The soundness flags, as skateproof::scalar's usage requirements (GCC's spelling; clang
# accepts it too): the interval templates are compiled in the consumer and change the rounding
# mode at run time (-frounding-math), and a*b+c must not become one FMA (-ffp-contract=off).
string(APPEND SKATEPROOF_PC_CFLAGS "-frounding-math -ffp-contract=off")
string(REGEX REPLACE " +" " " SKATEPROOF_PC_LIBS "${SKATEPROOF_PC_LIBS}")
string(STRIP "${SKATEPROOF_PC_LIBS}" SKATEPROOF_PC_LIBS)

# prefix relative to the .pc file (${pcfiledir}), so that the installed tree can move.
file(RELATIVE_PATH SKATEPROOF_PC_PREFIX_FROM_PCDIR /P/${CMAKE_INSTALL_LIBDIR}/pkgconfig /P)
string(REGEX REPLACE "/$" "" SKATEPROOF_PC_PREFIX_FROM_PCDIR "${SKATEPROOF_PC_PREFIX_FROM_PCDIR}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/skateproof.pc.in ${PROJECT_BINARY_DIR}/skateproof.pc
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/skateproof.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
