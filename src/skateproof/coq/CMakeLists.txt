# Coq export: writes a Coq development proving the transversality claims of a parameter set.
# Its symbolic prelude is the real Coq file Skateproof.v, embedded at build time as a raw
# string (skateproof_v.inc), so there is one copy of it.
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/include)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/Skateproof.v _prelude)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/skateproof_v.inc.tmp "R\"coq(${_prelude})coq\"\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/skateproof_v.inc.tmp
               ${_gen}/skateproof/coq/skateproof_v.inc COPYONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS Skateproof.v)
skateproof_layer(coq SOURCES export.cpp
                 DEPS skateproof::transverse skateproof::model skateproof::checker skateproof::io
                      tomlplusplus::tomlplusplus)
target_include_directories(skateproof_coq PRIVATE ${_gen})
