# flexjac's generated C (the paper's model, generated/paper/c, and the 3-D model,
# generated/threed/c) as a C/C++ library.
#
#   cmake -S . -B build/cmake -DCMAKE_INSTALL_PREFIX=/opt/flexjac && cmake --build build/cmake
#   cmake --install build/cmake
#
# Installs libflexjac (static; -DBUILD_SHARED_LIBS=ON for shared), the headers in
# include/flexjac/ (flexjac_api.h: the status-returning C API; flexjac.hpp: the C++17
# wrapper, with the 3-D model's flexjac_threed.hpp; flexjac.h: CasADi's functions;
# flexjac_decide.h; flexjac_batch.h: the SIMD loop; the flexjac_threed_* headers), the CMake
# package `flexjac` (find_package(flexjac) -> flexjac::flexjac, and flexjac::eigen where Eigen3
# is found: the C++ wrapper's Eigen overloads) and
# pkg-config's flexjac.pc.  add_subdirectory(path/to/flexjac) gives flexjac::flexjac too.
# Nothing here is generated: the sources are derive/'s output (make regenerate).
# 3.19: string(JSON), to read the sources from src/flexjac/csrc/extensions.json, the table the
# wheel's build (setup.py) and flexjac's build on first use read too.
cmake_minimum_required(VERSION 3.19)
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _flexjac_version REGEX "^version = ")
string(REGEX REPLACE "^version = \"([^\"]+)\".*" "\\1" _flexjac_version "${_flexjac_version}")
project(flexjac VERSION ${_flexjac_version} LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The library's models and their parts (model, api and batch sources, public headers): the
# table's "library" entry.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/src/flexjac/csrc/extensions.json" _flexjac_table)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${CMAKE_CURRENT_SOURCE_DIR}/src/flexjac/csrc/extensions.json")
set(FLEXJAC_SOURCES)
set(FLEXJAC_HEADERS)
set(FLEXJAC_INCLUDE_DIRS)
string(JSON _n_models LENGTH "${_flexjac_table}" library models)
string(JSON _n_parts LENGTH "${_flexjac_table}" library parts)
math(EXPR _last_model "${_n_models} - 1")
math(EXPR _last_part "${_n_parts} - 1")
foreach(_i RANGE ${_last_model})
  string(JSON _model GET "${_flexjac_table}" library models ${_i})
  string(JSON _dir GET "${_flexjac_table}" models ${_model} dir)
  set(_dir "${CMAKE_CURRENT_SOURCE_DIR}/${_dir}")
  list(APPEND FLEXJAC_INCLUDE_DIRS "$<BUILD_INTERFACE:${_dir}>")
  foreach(_k RANGE ${_last_part})
    string(JSON _part GET "${_flexjac_table}" library parts ${_k})
    string(JSON _file GET "${_flexjac_table}" models ${_model} ${_part})
    list(APPEND FLEXJAC_SOURCES "${_dir}/${_file}")
  endforeach()
  string(JSON _n_headers LENGTH "${_flexjac_table}" models ${_model} headers)
  math(EXPR _last_header "${_n_headers} - 1")
  foreach(_k RANGE ${_last_header})
    string(JSON _file GET "${_flexjac_table}" models ${_model} headers ${_k})
    list(APPEND FLEXJAC_HEADERS "${_dir}/${_file}")
  endforeach()
endforeach()

include(cmake/flexjacExtras.cmake)
# the generated headers' FLEXJAC_VERSION_* are this release's (derive/codegen/version.py)
foreach(_header IN LISTS FLEXJAC_HEADERS)
  if(_header MATCHES "_api\\.h$")
    flexjac_check_header_version("${_header}" "${PROJECT_VERSION}")
  endif()
endforeach()

add_library(flexjac ${FLEXJAC_SOURCES})
add_library(flexjac::flexjac ALIAS flexjac)
set_target_properties(flexjac PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      POSITION_INDEPENDENT_CODE ON VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME flexjac)
target_include_directories(flexjac PUBLIC
    ${FLEXJAC_INCLUDE_DIRS}
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/flexjac>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_library(FLEXJAC_LIBM m)
if(FLEXJAC_LIBM)
  target_link_libraries(flexjac PUBLIC m)
  set(FLEXJAC_PC_LIBM "-lm")
endif()

install(TARGETS flexjac EXPORT flexjacTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${FLEXJAC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexjac)

set(FLEXJAC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/flexjac)
install(EXPORT flexjacTargets NAMESPACE flexjac:: DESTINATION ${FLEXJAC_CMAKE_DIR})
configure_package_config_file(cmake/flexjacConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/flexjacConfig.cmake INSTALL_DESTINATION ${FLEXJAC_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flexjacConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexjacConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/flexjacConfigVersion.cmake
              cmake/flexjacExtras.cmake
        DESTINATION ${FLEXJAC_CMAKE_DIR})
# add_subdirectory(flexjac): the same variables and flexjac::eigen as find_package gives
flexjac_version_variables("${PROJECT_VERSION}")
flexjac_eigen_target(ON)
get_directory_property(_flexjac_parent PARENT_DIRECTORY)
if(_flexjac_parent)
  foreach(_v FLEXJAC_VERSION FLEXJAC_VERSION_MAJOR FLEXJAC_VERSION_MINOR FLEXJAC_VERSION_PATCH
          flexjac_EIGEN_FOUND)
    set(${_v} "${${_v}}" PARENT_SCOPE)
  endforeach()
endif()

configure_file(cmake/flexjac.pc.in ${CMAKE_CURRENT_BINARY_DIR}/flexjac.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexjac.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
