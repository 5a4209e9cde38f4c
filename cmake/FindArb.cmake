# FindArb: Arb (Debian's libflint-arb-dev, library flint-arb) and FLINT, as imported targets
# Arb::arb and FLINT::flint, with no absolute paths baked into a consumer's package.
#   Arb_FOUND, Arb_INCLUDE_DIR, Arb_LIBRARY, FLINT_INCLUDE_DIR, FLINT_LIBRARY
find_path(Arb_INCLUDE_DIR arb.h PATH_SUFFIXES flint-arb arb)
find_library(Arb_LIBRARY NAMES flint-arb arb)
find_path(FLINT_INCLUDE_DIR flint/flint.h)
find_library(FLINT_LIBRARY NAMES flint)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Arb REQUIRED_VARS Arb_LIBRARY Arb_INCLUDE_DIR FLINT_LIBRARY
                                  FLINT_INCLUDE_DIR)
if(Arb_FOUND)
  if(NOT TARGET FLINT::flint)
    add_library(FLINT::flint UNKNOWN IMPORTED)
    set_target_properties(FLINT::flint PROPERTIES IMPORTED_LOCATION "${FLINT_LIBRARY}"
                          INTERFACE_INCLUDE_DIRECTORIES "${FLINT_INCLUDE_DIR}")
  endif()
  if(NOT TARGET Arb::arb)
    add_library(Arb::arb UNKNOWN IMPORTED)
    set_target_properties(Arb::arb PROPERTIES IMPORTED_LOCATION "${Arb_LIBRARY}"
                          INTERFACE_INCLUDE_DIRECTORIES "${Arb_INCLUDE_DIR}"
                          INTERFACE_LINK_LIBRARIES FLINT::flint)
  endif()
endif()
mark_as_advanced(Arb_INCLUDE_DIR Arb_LIBRARY FLINT_INCLUDE_DIR FLINT_LIBRARY)
