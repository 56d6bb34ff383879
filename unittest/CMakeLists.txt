# FIBERFRIC unit and regression tests: system GoogleTest (never downloaded),
# linked against the LAMMPS library built by the top-level project.
find_package(GTest REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
include(GoogleTest)

# Open MPI as root in containers and CI needs these flags; 2 ranks on 2 cores
set(FIBERFRIC_MPIRUN ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 2)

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
fiberfric_gtest(test_fiber_hessian)
fiberfric_gtest(test_fiber_hessian_system)
fiberfric_gtest(test_min_fiber_newton)
fiberfric_gtest(test_fiber_contact_laws)
fiberfric_gtest(test_fiber_elastic)
fiberfric_gtest(test_fiber_mechanics)
fiberfric_gtest(test_fiber_errors)
fiberfric_gtest(test_fiber_parallel)
fiberfric_gtest(test_fiber_plugin)
fiberfric_gtest(test_pair_fiber_hertz_geometry)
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

# the parallel/restart tests again on 2 MPI ranks (each rank also builds a
# serial reference on MPI_COMM_SELF)
add_test(NAME mpi2.test_fiber_parallel
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_fiber_parallel>)
set_tests_properties(mpi2.test_fiber_parallel PROPERTIES TIMEOUT 120 PROCESSORS 2 LABELS mpi)

# pair fiber/hertz: same results on 2 and 4 ranks (4 oversubscribed on 2 cores)
add_test(NAME mpi2.test_pair_fiber_hertz_mpi
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_pair_fiber_hertz_mpi>)
add_test(NAME mpi4.test_pair_fiber_hertz_mpi
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 4
                 $<TARGET_FILE:test_pair_fiber_hertz_mpi>)
set_tests_properties(mpi2.test_pair_fiber_hertz_mpi mpi4.test_pair_fiber_hertz_mpi PROPERTIES
                     TIMEOUT 120 PROCESSORS 2 LABELS mpi)
add_test(NAME mpi2.test_pair_fiber_friction_parallel
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_pair_fiber_friction_parallel>)
set_tests_properties(mpi2.test_pair_fiber_friction_parallel PROPERTIES TIMEOUT 120 PROCESSORS 2
                     LABELS mpi)

# the assembled Hessian on 2 and 4 ranks, against a serial instance
add_test(NAME mpi2.test_fiber_hessian_system
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_fiber_hessian_system>)
add_test(NAME mpi4.test_fiber_hessian_system
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 4
                 $<TARGET_FILE:test_fiber_hessian_system>)
set_tests_properties(mpi2.test_fiber_hessian_system mpi4.test_fiber_hessian_system PROPERTIES
                     TIMEOUT 300 PROCESSORS 2 LABELS mpi)
add_test(NAME mpi2.test_min_fiber_newton
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_min_fiber_newton>)
set_tests_properties(mpi2.test_min_fiber_newton PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS mpi)

# the recorded reference physics on 2 and 4 ranks
add_test(NAME mpi2.test_pair_fiber_reference
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_pair_fiber_reference>)
add_test(NAME mpi4.test_pair_fiber_reference
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 4
                 $<TARGET_FILE:test_pair_fiber_reference>)
add_test(NAME mpi2.test_pair_fiber_candidates
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_pair_fiber_candidates>)
add_test(NAME mpi4.test_pair_fiber_candidates
         COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 4
                 $<TARGET_FILE:test_pair_fiber_candidates>)
set_tests_properties(mpi2.test_pair_fiber_reference mpi4.test_pair_fiber_reference
                     mpi2.test_pair_fiber_candidates mpi4.test_pair_fiber_candidates PROPERTIES
                     TIMEOUT 120 PROCESSORS 2 LABELS mpi)

# fix fiber/affine: same final coordinates on 2 ranks as serially
add_test(NAME mpi2.test_fix_fiber_affine_mpi
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_fix_fiber_affine_mpi>)
add_test(NAME mpi2.test_compute_fiber_stats_mpi
         COMMAND ${FIBERFRIC_MPIRUN} $<TARGET_FILE:test_compute_fiber_stats_mpi>)
set_tests_properties(mpi2.test_fix_fiber_affine_mpi mpi2.test_compute_fiber_stats_mpi PROPERTIES
                     TIMEOUT 120 PROCESSORS 2 LABELS mpi)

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
