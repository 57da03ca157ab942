# Finds SUMO's libsumo C++ API as shipped by Debian's `sumo` package.
# Defines SUMO::libsumo (libsumocpp) and SUMO_HOME_DIR (the share folder).
find_path(SUMO_INCLUDE_DIR libsumo/libsumo.h PATHS /usr/include /usr/local/include)
find_library(SUMO_LIBSUMO_LIBRARY NAMES sumocpp libsumocpp PATHS /usr/lib /usr/lib/x86_64-linux-gnu)
find_path(SUMO_HOME_DIR data/xsd/net_file.xsd PATHS /usr/share/sumo /usr/local/share/sumo)
find_program(SUMO_NETCONVERT netconvert)
find_program(SUMO_NETGENERATE netgenerate)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SUMO REQUIRED_VARS SUMO_INCLUDE_DIR SUMO_LIBSUMO_LIBRARY)
if(SUMO_FOUND AND NOT TARGET SUMO::libsumo)
  add_library(SUMO::libsumo UNKNOWN IMPORTED)
  set_target_properties(SUMO::libsumo PROPERTIES
    IMPORTED_LOCATION ${SUMO_LIBSUMO_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${SUMO_INCLUDE_DIR})
endif()
