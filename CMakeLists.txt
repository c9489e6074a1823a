# flexjac's generated C (the paper's model, generated/paper/c, and the 3-D model,
# generated/threed/c) as a C/C++ library.
#
#   cmake -S . -B build/cmake -DCMAKE_INSTALL_PREFIX=/opt/flexjac && cmake --build build/cmake
#   cmake --install build/cmake
#
# Installs libflexjac (static; -DBUILD_SHARED_LIBS=ON for shared), the headers in
# include/flexjac/ (flexjac_api.h: the status-returning C API; flexjac.hpp: the C++17
# wrapper; flexjac.h: CasADi's functions; flexjac_decide.h; flexjac_batch.h: the SIMD
# loop), the CMake package `flexjac` (find_package(flexjac) -> flexjac::flexjac) and
# pkg-config's flexjac.pc.  add_subdirectory(path/to/flexjac) gives flexjac::flexjac too.
# Nothing here is generated: the sources are derive/'s output (make regenerate).
cmake_minimum_required(VERSION 3.14)
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _flexjac_version REGEX "^version = ")
string(REGEX REPLACE "^version = \"([^\"]+)\".*" "\\1" _flexjac_version "${_flexjac_version}")
project(flexjac VERSION ${_flexjac_version} LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FLEXJAC_C_DIR "${CMAKE_CURRENT_SOURCE_DIR}/generated/paper/c")
set(FLEXJAC_HEADERS
    ${FLEXJAC_C_DIR}/flexjac.h ${FLEXJAC_C_DIR}/flexjac_api.h ${FLEXJAC_C_DIR}/flexjac_decide.h
    ${FLEXJAC_C_DIR}/flexjac_batch.h ${FLEXJAC_C_DIR}/flexjac.hpp)

# The 3-D model (generated/threed/c, prefix flexjac_threed_): the same library, its own headers.
set(FLEXJAC_THREED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/generated/threed/c")
list(APPEND FLEXJAC_HEADERS
    ${FLEXJAC_THREED_DIR}/flexjac_threed.h ${FLEXJAC_THREED_DIR}/flexjac_threed_api.h
    ${FLEXJAC_THREED_DIR}/flexjac_threed_decide.h ${FLEXJAC_THREED_DIR}/flexjac_threed_batch.h)

add_library(flexjac
    ${FLEXJAC_C_DIR}/flexjac.c ${FLEXJAC_C_DIR}/flexjac_api.c ${FLEXJAC_C_DIR}/flexjac_batch.c
    ${FLEXJAC_THREED_DIR}/flexjac_threed.c ${FLEXJAC_THREED_DIR}/flexjac_threed_api.c
    ${FLEXJAC_THREED_DIR}/flexjac_threed_batch.c)
add_library(flexjac::flexjac ALIAS flexjac)
set_target_properties(flexjac PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      POSITION_INDEPENDENT_CODE ON VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME flexjac)
target_include_directories(flexjac PUBLIC
    $<BUILD_INTERFACE:${FLEXJAC_C_DIR}> $<BUILD_INTERFACE:${FLEXJAC_THREED_DIR}>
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
        DESTINATION ${FLEXJAC_CMAKE_DIR})

configure_file(cmake/flexjac.pc.in ${CMAKE_CURRENT_BINARY_DIR}/flexjac.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexjac.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
