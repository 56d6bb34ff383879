# FIBERFRIC: builds LAMMPS (its own CMake project) with MPI, MOLECULE,
# GRANULAR, PLUGIN and the out-of-tree FIBERFRIC package compiled in, plus the
# package as a loadable plugin and its test suite.
cmake_minimum_required(VERSION 3.16)
project(fiberfric CXX)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(FIBERFRIC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/FIBERFRIC)

# LAMMPS tree: the user's own (-DLAMMPS_SOURCE_DIR=<tree or tree/src>) or a
# release fetched beforehand into .cache/lammps-<release> by tools/get-lammps.sh
# (tools/fiberfric-build.sh does that; configuring never downloads).
set(FIBERFRIC_LAMMPS 2025 CACHE STRING "LAMMPS release in .cache/ when LAMMPS_SOURCE_DIR is empty")
set_property(CACHE FIBERFRIC_LAMMPS PROPERTY STRINGS 2025 2021)
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (empty: .cache/lammps-FIBERFRIC_LAMMPS)")
if(LAMMPS_SOURCE_DIR)
  get_filename_component(LAMMPS_TREE ${LAMMPS_SOURCE_DIR} ABSOLUTE)
  if(EXISTS ${LAMMPS_TREE}/version.h AND NOT EXISTS ${LAMMPS_TREE}/cmake/CMakeLists.txt)
    get_filename_component(LAMMPS_TREE ${LAMMPS_TREE}/.. ABSOLUTE)
  endif()
else()
  if(NOT FIBERFRIC_LAMMPS MATCHES "^(2025|2021)$")
    message(FATAL_ERROR "FIBERFRIC_LAMMPS=${FIBERFRIC_LAMMPS}: allowed are 2025 and 2021")
  endif()
  set(LAMMPS_TREE ${CMAKE_CURRENT_SOURCE_DIR}/.cache/lammps-${FIBERFRIC_LAMMPS})
  if(NOT EXISTS ${LAMMPS_TREE}/cmake/CMakeLists.txt)
    message(FATAL_ERROR "No LAMMPS tree in ${LAMMPS_TREE}: fetch it with "
                        "'tools/get-lammps.sh ${FIBERFRIC_LAMMPS}', or pass -DLAMMPS_SOURCE_DIR=<LAMMPS tree>")
  endif()
endif()
if(NOT EXISTS ${LAMMPS_TREE}/cmake/CMakeLists.txt)
  message(FATAL_ERROR "${LAMMPS_TREE} is not a LAMMPS source tree (no cmake/CMakeLists.txt)")
endif()

# The LAMMPS version from the tree's own version.h, as the number YYYYMMDD
# that fiber_version.h selects API forms by (the same script as Install.sh).
set(FIBERFRIC_GENERATED_DIR ${CMAKE_BINARY_DIR}/fiberfric)
file(MAKE_DIRECTORY ${FIBERFRIC_GENERATED_DIR})
execute_process(COMMAND sh ${FIBERFRIC_DIR}/fiber_lammps_version.sh ${LAMMPS_TREE}/src/version.h
                OUTPUT_FILE ${FIBERFRIC_GENERATED_DIR}/fiber_lammps_version.h.tmp
                RESULT_VARIABLE version_result)
if(NOT version_result EQUAL 0)
  message(FATAL_ERROR "Cannot read the LAMMPS version from ${LAMMPS_TREE}/src/version.h")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
                ${FIBERFRIC_GENERATED_DIR}/fiber_lammps_version.h.tmp
                ${FIBERFRIC_GENERATED_DIR}/fiber_lammps_version.h)
file(STRINGS ${FIBERFRIC_GENERATED_DIR}/fiber_lammps_version.h FIBERFRIC_LAMMPS_VERSION
     REGEX "define FIBERFRIC_LAMMPS_VERSION")
string(REGEX REPLACE ".* " "" FIBERFRIC_LAMMPS_VERSION "${FIBERFRIC_LAMMPS_VERSION}")
message(STATUS "FIBERFRIC: building against LAMMPS ${FIBERFRIC_LAMMPS_VERSION} in ${LAMMPS_TREE}")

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
set(DOWNLOAD_POTENTIALS OFF CACHE BOOL "" FORCE)
# dump image writes PNG (examples/cycle renders the assembly, Fig. 1)
set(WITH_PNG ON CACHE BOOL "" FORCE)
foreach(pkg MOLECULE GRANULAR PLUGIN)
  set(PKG_${pkg} ON CACHE BOOL "" FORCE)
endforeach()
add_subdirectory(${LAMMPS_TREE}/cmake lammps)

# The package sources, compiled once with LAMMPS's include paths and
# definitions, for both liblammps (built-in styles) and the plugin.
find_package(MPI REQUIRED COMPONENTS CXX)
option(FIBERFRIC_BUILTIN "compile the FIBERFRIC styles into liblammps" ON)
file(GLOB FIBERFRIC_SOURCES CONFIGURE_DEPENDS ${FIBERFRIC_DIR}/*.cpp)
set(LAMMPS_STYLES_DIR ${CMAKE_BINARY_DIR}/lammps/styles)
add_library(fiberfric_objects OBJECT ${FIBERFRIC_SOURCES})
set_target_properties(fiberfric_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fiberfric_objects PRIVATE ${FIBERFRIC_DIR} ${FIBERFRIC_GENERATED_DIR}
                           $<TARGET_PROPERTY:lammps,INCLUDE_DIRECTORIES>)
target_compile_definitions(fiberfric_objects PRIVATE $<TARGET_PROPERTY:lammps,COMPILE_DEFINITIONS>)
target_compile_options(fiberfric_objects PRIVATE $<TARGET_PROPERTY:lammps,COMPILE_OPTIONS>)
# min_style fiber/newton factorises the sparse Hessian with Eigen (header only)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(fiberfric_objects PRIVATE MPI::MPI_CXX Eigen3::Eigen)

# Register FIBERFRIC like a LAMMPS package, without patching LAMMPS.
if(FIBERFRIC_BUILTIN)
  RegisterStyles(${FIBERFRIC_DIR})
  target_sources(lammps PRIVATE $<TARGET_OBJECTS:fiberfric_objects>)
  target_include_directories(lammps PRIVATE ${FIBERFRIC_DIR} ${FIBERFRIC_GENERATED_DIR})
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
                                   $<TARGET_OBJECTS:fiberfric_objects>)
target_include_directories(fiberfricplugin PRIVATE ${FIBERFRIC_DIR} ${FIBERFRIC_GENERATED_DIR}
                           ${LAMMPS_STYLES_DIR})
target_link_libraries(fiberfricplugin PRIVATE lammps)
set_target_properties(fiberfricplugin PROPERTIES PREFIX "" LINK_FLAGS "-rdynamic")

find_package(Python3 COMPONENTS Interpreter)
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(unittest)
endif()
