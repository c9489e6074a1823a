# What CMakeLists.txt (the source tree, add_subdirectory) and flexjacConfig.cmake (find_package)
# share: the version variables and the optional Eigen target.
#
#   FLEXJAC_VERSION, FLEXJAC_VERSION_MAJOR/MINOR/PATCH   the release (pyproject.toml's version;
#       the headers' macros of the same names carry the same numbers)
#   flexjac::eigen   where find_package(Eigen3) finds Eigen: flexjac::flexjac, Eigen3::Eigen and
#       FLEXJAC_WITH_EIGEN, which turns on flexjac.hpp's Eigen overloads (flexjac::threed)
#   flexjac_EIGEN_FOUND   TRUE where flexjac::eigen exists

# The version variables from a version string, in the caller's scope.
macro(flexjac_version_variables version)
  set(FLEXJAC_VERSION "${version}")
  string(REGEX MATCH "^([0-9]+)\\.([0-9]+)\\.([0-9]+)" _flexjac_v "${version}")
  set(FLEXJAC_VERSION_MAJOR ${CMAKE_MATCH_1})
  set(FLEXJAC_VERSION_MINOR ${CMAKE_MATCH_2})
  set(FLEXJAC_VERSION_PATCH ${CMAKE_MATCH_3})
endmacro()

# A generated header whose FLEXJAC_VERSION_* macros are not ${version} was generated from
# another release: configuring with it would ship mismatched numbers.
function(flexjac_check_header_version header version)
  flexjac_version_variables("${version}")
  foreach(_part MAJOR MINOR PATCH)
    file(STRINGS "${header}" _line REGEX "^#define FLEXJAC_VERSION_${_part} ")
    string(REGEX REPLACE "^#define FLEXJAC_VERSION_${_part} ([0-9]+).*" "\\1" _value "${_line}")
    if(NOT "${_value}" STREQUAL "${FLEXJAC_VERSION_${_part}}")
      message(FATAL_ERROR "${header}: FLEXJAC_VERSION_${_part} is '${_value}', pyproject.toml's "
                          "version is ${version}: run `make regenerate`")
    endif()
  endforeach()
endfunction()

# flexjac::eigen where Eigen3 is found (quietly: Eigen is optional).  global: ON in the source
# tree, where the consumer's directory must see the targets of this one.
macro(flexjac_eigen_target global)
  if(NOT TARGET Eigen3::Eigen)
    find_package(Eigen3 3.3 QUIET NO_MODULE)
  endif()
  if(TARGET Eigen3::Eigen AND NOT TARGET flexjac::eigen)
    if(${global})
      get_target_property(_flexjac_eigen_imported Eigen3::Eigen IMPORTED)
      get_target_property(_flexjac_eigen_global Eigen3::Eigen IMPORTED_GLOBAL)
      if(_flexjac_eigen_imported AND NOT _flexjac_eigen_global)
        set_target_properties(Eigen3::Eigen PROPERTIES IMPORTED_GLOBAL TRUE)
      endif()
      add_library(flexjac_eigen INTERFACE)
      target_link_libraries(flexjac_eigen INTERFACE flexjac::flexjac Eigen3::Eigen)
      target_compile_definitions(flexjac_eigen INTERFACE FLEXJAC_WITH_EIGEN)
      add_library(flexjac::eigen ALIAS flexjac_eigen)
    else()
      add_library(flexjac::eigen INTERFACE IMPORTED)
      set_target_properties(flexjac::eigen PROPERTIES
          INTERFACE_LINK_LIBRARIES "flexjac::flexjac;Eigen3::Eigen"
          INTERFACE_COMPILE_DEFINITIONS FLEXJAC_WITH_EIGEN)
    endif()
  endif()
  if(TARGET flexjac::eigen)
    set(flexjac_EIGEN_FOUND TRUE)
  else()
    set(flexjac_EIGEN_FOUND FALSE)
  endif()
endmacro()
