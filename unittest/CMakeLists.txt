# FIBERFRIC unit and regression tests: system GoogleTest (never downloaded),
# linked against the LAMMPS library built by the top-level project.
find_package(GTest REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
include(GoogleTest)


add_library(fiberfric_testmain STATIC main.cpp)
target_link_libraries(fiberfric_testmain PUBLIC GTest::gmock GTest::gtest MPI::MPI_CXX)

# a GoogleTest executable; each of its tests becomes a CTest test (serial)
function(fiberfric_gtest name)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # LAMMPS's src/ comes with the lammps target (PUBLIC include directory)
  target_include_directories(${name} PRIVATE ${FIBERFRIC_DIR} ${FIBERFRIC_GENERATED_DIR}
                                             ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE fiberfric_testmain lammps GTest::gmock GTest::gtest
                                                MPI::MPI_CXX)
  target_compile_definitions(${name} PRIVATE
    FIBERFRIC_PLUGIN_PATH="$<TARGET_FILE:fiberfricplugin>"
    FIBERFRIC_TEST_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/inputs"
    FIBERFRIC_TEST_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/reference")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS unit)
endfunction()

fiberfric_gtest(test_fiber_geometry)
fiberfric_gtest(test_fiber_segment_closest)
fiberfric_gtest(test_fiber_cell)
fiberfric_gtest(test_fiber_hessian)
fiberfric_gtest(test_fiber_hessian_system)
fiberfric_gtest(test_fiber_pcg)
target_link_libraries(test_fiber_pcg PRIVATE Eigen3::Eigen)
fiberfric_gtest(test_min_fiber_newton)
fiberfric_gtest(test_fiber_contact_laws)
fiberfric_gtest(test_fiber_elastic)
fiberfric_gtest(test_fiber_mechanics)
fiberfric_gtest(test_fiber_errors)
fiberfric_gtest(test_fiber_parallel)
fiberfric_gtest(test_fiber_plugin)
fiberfric_gtest(test_pair_fiber_hertz)
fiberfric_gtest(test_pair_fiber_hertz_mpi)
fiberfric_gtest(test_pair_fiber_friction)
fiberfric_gtest(test_pair_fiber_friction_parallel)
fiberfric_gtest(test_fix_fiber_affine)
fiberfric_gtest(test_fix_fiber_affine_mpi)
fiberfric_gtest(test_compute_fiber_stats)
fiberfric_gtest(test_compute_fiber_stats_mpi)
fiberfric_gtest(test_compute_fiber_contacts)
fiberfric_gtest(test_fiber_extremes)
fiberfric_gtest(test_pair_fiber_reference)
fiberfric_gtest(test_pair_fiber_candidates)
add_dependencies(test_fiber_plugin fiberfricplugin)

# a test program again under mpirun (as root in containers and CI: Open MPI
# needs --allow-run-as-root), once per rank count given (2 and 4 on
# 2 cores: 4 oversubscribed); each of its tests compares with a serial
# instance on MPI_COMM_SELF where it says so
function(fiberfric_mpi_test name timeout)
  foreach(np ${ARGN})
    add_test(NAME mpi${np}.${name}
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np ${np}
                     $<TARGET_FILE:${name}>)
    set_tests_properties(mpi${np}.${name} PROPERTIES TIMEOUT ${timeout} PROCESSORS 2 LABELS mpi)
  endforeach()
endfunction()

# the parallel/restart tests (each rank also builds a serial reference)
fiberfric_mpi_test(test_fiber_parallel 120 2)
# pair fiber/hertz: same results on 2 and 4 ranks
fiberfric_mpi_test(test_pair_fiber_hertz_mpi 120 2 4)
fiberfric_mpi_test(test_pair_fiber_friction_parallel 120 2)
# the assembled Hessian and the Newton minimizer, against a serial instance
fiberfric_mpi_test(test_fiber_hessian_system 300 2 4)
fiberfric_mpi_test(test_min_fiber_newton 300 2)
# the recorded reference physics; candidates without rebuilds
fiberfric_mpi_test(test_pair_fiber_reference 120 2 4)
fiberfric_mpi_test(test_pair_fiber_candidates 120 2 4)
# fix fiber/affine: same final coordinates on 2 ranks as serially
fiberfric_mpi_test(test_fix_fiber_affine_mpi 120 2)
fiberfric_mpi_test(test_compute_fiber_stats_mpi 120 2)

# lmp itself on a tiny input: checks the numbers it prints, serially and on
# 2 ranks. Expected values computed independently (closed forms of the bond
# and bend energies for the input's 4 nodes; fx1 = K_S*0.1/l0^2: the bend
# force on the end node is perpendicular to its segment, along y).
set(check_script ${CMAKE_CURRENT_SOURCE_DIR}/check_lmp_output.cmake)
set(stretch_expect -DEXPECT_ebond=2.1938698217890007 -DEXPECT_eangle=0.42473531523656854
                   -DEXPECT_fx1=20.0)
add_test(NAME lmp.in.stretch
         COMMAND ${CMAKE_COMMAND} -DLMP=$<TARGET_FILE:lmp>
                 -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/inputs/in.stretch
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/lmp_serial ${stretch_expect}
                 -P ${check_script})
add_test(NAME mpi2.lmp.in.stretch
         COMMAND ${CMAKE_COMMAND} -DLMP=$<TARGET_FILE:lmp> -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DNP=2
                 -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/inputs/in.stretch
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/lmp_mpi2 ${stretch_expect}
                 -P ${check_script})
set_tests_properties(lmp.in.stretch mpi2.lmp.in.stretch PROPERTIES TIMEOUT 60 LABELS lmp)
set_tests_properties(mpi2.lmp.in.stretch PROPERTIES PROCESSORS 2)

# physics sanity of the paper's protocol on 40 fibers (examples/cycle and
# examples/moduli): converged states, jamming, monotonic P, hysteresis with
# friction, the unconverged flag, B > 0
add_test(NAME physics.cycle_moduli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/physics/check_cycle_physics.sh
                 $<TARGET_FILE:lmp> ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_BINARY_DIR}/physics_cycle)
set_tests_properties(physics.cycle_moduli PROPERTIES TIMEOUT 600 PROCESSORS 2 LABELS physics)

# the make route (tools/install-into-lammps.sh, Install.sh, make yes-fiberfric)
# on a copy of this build's LAMMPS tree: version header, compiles, uninstall
add_test(NAME make_route
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_route/check_make_route.sh ${LAMMPS_TREE}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/make_route ${MPI_CXX_COMPILER})
set_tests_properties(make_route PROPERTIES TIMEOUT 300 LABELS build)
