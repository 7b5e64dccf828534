# ViSP core (GPL) for test oracles and comparison benchmarks only: never link it into a shipped target.
# Debian's libvisp-core-dev has no CMake package of its own, so find the header and library.
find_path(VISP_CORE_INCLUDE_DIR visp3/core/vpMomentObject.h PATH_SUFFIXES x86_64-linux-gnu aarch64-linux-gnu)
find_library(VISP_CORE_LIBRARY visp_core)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(ViSPCore DEFAULT_MSG VISP_CORE_INCLUDE_DIR VISP_CORE_LIBRARY)
if(ViSPCore_FOUND AND NOT TARGET ViSP::core)
  add_library(ViSP::core UNKNOWN IMPORTED)
  set_target_properties(ViSP::core PROPERTIES IMPORTED_LOCATION ${VISP_CORE_LIBRARY}
                                              INTERFACE_INCLUDE_DIRECTORIES ${VISP_CORE_INCLUDE_DIR})
endif()
