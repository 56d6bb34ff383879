# FIBERFRIC: builds LAMMPS (its own CMake project) with MPI, MOLECULE,
# GRANULAR, PLUGIN and the out-of-tree FIBERFRIC package compiled in, plus the
# package as a loadable plugin and its test suite.
cmake_minimum_required(VERSION 3.16)
project(fiberfric CXX)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(FIBERFRIC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/FIBERFRIC)

# LAMMPS tree: the user's own (-DLAMMPS_SOURCE_DIR=<tree or tree/src>) or the
# release Debian packages, fetched once into .cache/ by tools/get-lammps.sh.
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (empty: fetch Debian's release)")
if(LAMMPS_SOURCE_DIR)
  get_filename_component(LAMMPS_TREE ${LAMMPS_SOURCE_DIR} ABSOLUTE)
  if(EXISTS ${LAMMPS_TREE}/version.h AND NOT EXISTS ${LAMMPS_TREE}/cmake/CMakeLists.txt)
    get_filename_component(LAMMPS_TREE ${LAMMPS_TREE}/.. ABSOLUTE)
  endif()
else()
  execute_process(COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/get-lammps.sh
                  OUTPUT_VARIABLE LAMMPS_TREE OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE fetch_result)
  if(NOT fetch_result EQUAL 0)
    message(FATAL_ERROR "Could not obtain the LAMMPS source (tools/get-lammps.sh failed); "
                        "pass -DLAMMPS_SOURCE_DIR=<LAMMPS tree> to use your own")
  endif()
endif()
if(NOT EXISTS ${LAMMPS_TREE}/cmake/CMakeLists.txt)
  message(FATAL_ERROR "${LAMMPS_TREE} is not a LAMMPS source tree (no cmake/CMakeLists.txt)")
endif()
message(STATUS "FIBERFRIC: building against LAMMPS in ${LAMMPS_TREE}")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# LAMMPS's own options. Its ENABLE_TESTING would download googletest: the
# package's tests use the system GoogleTest instead.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(BUILD_SHARED_LIBS ON CACHE BOOL "plugins need a shared liblammps")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
set(ENABLE_TESTING OFF CACHE BOOL "" FORCE)
foreach(pkg MOLECULE GRANULAR PLUGIN)
  set(PKG_${pkg} ON CACHE BOOL "" FORCE)
endforeach()
add_subdirectory(${LAMMPS_TREE}/cmake lammps)

# Register FIBERFRIC like a LAMMPS package, without patching LAMMPS.
option(FIBERFRIC_BUILTIN "compile the FIBERFRIC styles into liblammps" ON)
file(GLOB FIBERFRIC_SOURCES CONFIGURE_DEPENDS ${FIBERFRIC_DIR}/*.cpp)
set(LAMMPS_STYLES_DIR ${CMAKE_BINARY_DIR}/lammps/styles)
if(FIBERFRIC_BUILTIN)
  RegisterStyles(${FIBERFRIC_DIR})
  target_sources(lammps PRIVATE ${FIBERFRIC_SOURCES})
  target_include_directories(lammps PRIVATE ${FIBERFRIC_DIR})
  GenerateStyleHeaders(${LAMMPS_STYLES_DIR})
  # list the package in "lmp -h" beside LAMMPS's own
  file(READ ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h.tmp pkgs)
  string(REPLACE "  NULL\n" "  \"FIBERFRIC\",\n  NULL\n" pkgs "${pkgs}")
  file(WRITE ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h.tmp "${pkgs}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
                  ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h.tmp ${LAMMPS_STYLES_DIR}/lmpinstalledpkgs.h)
endif()

# The same styles as a plugin for any LAMMPS built with PLUGIN (plugin load).
add_library(fiberfricplugin MODULE ${FIBERFRIC_DIR}/plugin/fiberfricplugin.cpp
                                   ${FIBERFRIC_SOURCES})
target_include_directories(fiberfricplugin PRIVATE ${FIBERFRIC_DIR} ${LAMMPS_STYLES_DIR})
target_link_libraries(fiberfricplugin PRIVATE lammps)
set_target_properties(fiberfricplugin PROPERTIES PREFIX "" LINK_FLAGS "-rdynamic")

find_package(Python3 COMPONENTS Interpreter)
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(unittest)
endif()
