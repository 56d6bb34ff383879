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
fiberfric_gtest(test_compute_fiber_moduli)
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
# needs --allow-run-as-root), once per rank count given (2, 3 and 4 on
# 2 cores: 3 and 4 oversubscribed; 3 splits the box unevenly, into thirds);
# each of its tests compares with a serial instance on MPI_COMM_SELF where
# it says so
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
# pair fiber/hertz: same results on 2, 3 and 4 ranks
fiberfric_mpi_test(test_pair_fiber_hertz_mpi 300 2 3 4)
fiberfric_mpi_test(test_pair_fiber_friction_parallel 120 2)
# the assembled Hessian and the Newton minimizer, against a serial instance
fiberfric_mpi_test(test_fiber_hessian_system 300 2 3 4)
fiberfric_mpi_test(test_min_fiber_newton 300 2)
fiberfric_mpi_test(test_compute_fiber_moduli 300 2)
# the recorded reference physics; candidates without rebuilds
fiberfric_mpi_test(test_pair_fiber_reference 120 2 3 4)
fiberfric_mpi_test(test_pair_fiber_candidates 120 2 3 4)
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
# the frictional protocol on 8 ranks oversubscribed against 1: below jamming
# the same states (rho, z), all converged (the run is restricted to what
# converges on 1 rank too: the script's header)
add_test(NAME physics.friction_8ranks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/physics/check_friction_ranks.sh
                 $<TARGET_FILE:lmp> ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_BINARY_DIR}/physics_friction_8ranks
                 ${MPIEXEC_EXECUTABLE})
set_tests_properties(physics.friction_8ranks PROPERTIES TIMEOUT 900 PROCESSORS 2 LABELS "physics;mpi")

# doc/results.md regenerated from doc/data is the committed page
# (unittest/results/check_results.sh)
add_test(NAME results.up_to_date
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results/check_results.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/results)
set_tests_properties(results.up_to_date PROPERTIES TIMEOUT 120 LABELS results)

# the make route (tools/install-into-lammps.sh, Install.sh, make yes-fiberfric)
# on a copy of this build's LAMMPS tree: version header, compiles, uninstall
add_test(NAME make_route
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_route/check_make_route.sh ${LAMMPS_TREE}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/make_route ${MPI_CXX_COMPILER})
set_tests_properties(make_route PROPERTIES TIMEOUT 300 LABELS build)

# input checks (tools/check_settings.lmp in in.cycle and in.moduli, and
# tools/paper_study.sh's): one test per impossible setting, which must fail
# at once naming it; a valid control per input. Each prints the time it took.
# in.cycle's control (2 fibers, one state each way: Pmax below the first P)
# writes the restart the in.moduli tests read.
set(input_work ${CMAKE_CURRENT_BINARY_DIR}/input)
set(input_restart ${input_work}/cycle.valid/restart.1.1)
function(fiberfric_input_test name expect)
  string(REGEX MATCH "^[a-z]+" target ${name})
  add_test(NAME input.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/input/check_input.sh $<TARGET_FILE:lmp>
                   ${CMAKE_SOURCE_DIR} ${input_work}/${name} ${target} "${expect}" ${ARGN})
  set_tests_properties(input.${name} PROPERTIES TIMEOUT 30 LABELS input)
endfunction()
fiberfric_input_test(cycle.valid ok Nf=2 Pmax=1e-12 Pmin=1e-13 ncycle=1 save=1 analyze=no images=no)
set_tests_properties(input.cycle.valid PROPERTIES FIXTURES_SETUP input_restart)
fiberfric_input_test(cycle.gamma "ERROR: gamma = -0.1:" gamma=-0.1)
fiberfric_input_test(cycle.law "ERROR: law = cubic:" law=cubic)
fiberfric_input_test(cycle.N "ERROR: N = 0:" N=0)
fiberfric_input_test(cycle.N_integer "ERROR: N = 2.5:" N=2.5)
fiberfric_input_test(cycle.Nf "ERROR: Nf = 0:" Nf=0)
fiberfric_input_test(cycle.Nf_integer "ERROR: Nf = 2.5:" Nf=2.5)
fiberfric_input_test(cycle.aspect "ERROR: aspect = 1:" aspect=1)
# 2.4 (aspect-1)/(aspect N) = 0.57 at the default N 4, aspect 20
fiberfric_input_test(cycle.box "ERROR: box = 0.57:" box=0.57)
fiberfric_input_test(cycle.dvv_low "ERROR: dvv = 0:" dvv=0)
fiberfric_input_test(cycle.dvv_high "ERROR: dvv = 0.5:" dvv=0.5)
fiberfric_input_test(cycle.Pmax "ERROR: Pmax = 1e-5:" Pmax=1e-5)
fiberfric_input_test(cycle.refine_low "ERROR: refine = -0.001:" refine=-0.001)
fiberfric_input_test(cycle.refine_high "ERROR: refine = 0.03:" refine=0.03)
fiberfric_input_test(cycle.ftol "ERROR: ftol = 0:" ftol=0)
fiberfric_input_test(moduli.valid ok file=${input_restart})
fiberfric_input_test(moduli.N "ERROR: N = 0:" N=0 file=${input_restart})
fiberfric_input_test(moduli.ftol "ERROR: ftol = -1:" ftol=-1 file=${input_restart})
fiberfric_input_test(moduli.eps "ERROR: eps = 0:" eps=0 file=${input_restart})
fiberfric_input_test(moduli.deps "ERROR: deps = 0.02:" deps=0.02 file=${input_restart})
fiberfric_input_test(moduli.deps_steps "ERROR: deps = 0.003:" deps=0.003 file=${input_restart})
fiberfric_input_test(moduli.file "ERROR: file = ${input_work}/none:" file=${input_work}/none)
fiberfric_input_test(moduli.linear "ERROR: linear = maybe:" linear=maybe file=${input_restart})
fiberfric_input_test(moduli.file_N "ERROR: N = 8:" N=8 file=${input_restart})
# a state with negative curvature: in.moduli without linear response
add_test(NAME input.moduli.unstable
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/input/check_unstable.sh $<TARGET_FILE:lmp>
                 ${CMAKE_SOURCE_DIR} ${input_work}/moduli.unstable)
set_tests_properties(input.moduli.unstable PROPERTIES TIMEOUT 60 LABELS input)
set_tests_properties(input.moduli.valid input.moduli.N input.moduli.ftol input.moduli.eps
                     input.moduli.deps input.moduli.deps_steps input.moduli.file_N
                     PROPERTIES FIXTURES_REQUIRED input_restart)
fiberfric_input_test(study.valid ok)
fiberfric_input_test(study.GAMMAS "ERROR: GAMMAS = '-0.1':" "GAMMAS=0 -0.1")
fiberfric_input_test(study.SEEDS "ERROR: SEEDS = 'x':" "SEEDS=1 x")
fiberfric_input_test(study.NF "ERROR: NF = '0':" NF=0)
fiberfric_input_test(study.N "ERROR: N = '1.5':" N=1.5)
fiberfric_input_test(study.KN "ERROR: KN = '0':" KN=0)
fiberfric_input_test(study.KT "ERROR: KT = '-1':" KT=-1)
fiberfric_input_test(study.NMOD "ERROR: NMOD = '0':" NMOD=0)
fiberfric_input_test(study.DEPS "ERROR: DEPS = '0':" DEPS=0)
fiberfric_input_test(study.JOBS "ERROR: JOBS = '0':" JOBS=0)
fiberfric_input_test(cycle.checkpoint "ERROR: checkpoint = -1:" checkpoint=-1)
fiberfric_input_test(cycle.resume "ERROR: resume = maybe:" resume=maybe)
fiberfric_input_test(cycle.progress "ERROR: progress = file:" progress=file)
fiberfric_input_test(cycle.resume_none "ERROR: resume yes: no checkpoint" resume=yes)
# a checkpoint of other settings (the variables the check reads, as
# tools/cycle_checkpoint.lmp writes them): the error names the checkpoint's
fiberfric_input_test(cycle.resume_settings
                     "ERROR: resume yes: cycle.dat.checkpoint was made with gamma=0,N=4,"
                     COPY=${CMAKE_CURRENT_SOURCE_DIR}/input/checkpoint.gamma0:cycle.dat.checkpoint
                     resume=yes gamma=0.5)

# checkpoint and resume (unittest/resume/check_resume.sh): a run killed by a
# signal from the test after K rows, then resumed, writes the file of an
# uninterrupted run to the byte: in.cycle at gamma_S 0 and 0.5 (the springs
# through the restart file) on 1 and 2 ranks, killed in the refinement of
# rho_C (its bisection is rows 12-16 of 31 at gamma_S 0, 4-8 of 24 at 0.5,
# on 1 rank: the resume goes on with the checkpoint's bisection step and
# then back to the coarse state), and in.moduli at gamma_S 0.5 (killed in
# the jammed compression, where contacts stick)
foreach(np 1 2)
  foreach(gamma 0 0.5)
    if(gamma STREQUAL "0")
      set(rows 14)
    else()
      set(rows 6)
    endif()
    add_test(NAME resume.cycle.np${np}.g${gamma}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume/check_resume.sh $<TARGET_FILE:lmp>
                     ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/resume/cycle.np${np}.g${gamma}
                     ${np} ${gamma} ${rows})
    set_tests_properties(resume.cycle.np${np}.g${gamma} PROPERTIES TIMEOUT 600 PROCESSORS 2
                         LABELS resume)
  endforeach()
endforeach()
add_test(NAME resume.moduli.np1.g0.5
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume/check_resume.sh $<TARGET_FILE:lmp>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/resume/moduli.np1.g0.5 1 0.5 8 moduli)
set_tests_properties(resume.moduli.np1.g0.5 PROPERTIES TIMEOUT 900 PROCESSORS 2 LABELS resume)
# without friction in.moduli also writes the linear-response moduli, which the
# checkpoint carries past branch 0
add_test(NAME resume.moduli.np1.g0
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume/check_resume.sh $<TARGET_FILE:lmp>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/resume/moduli.np1.g0 1 0 8 moduli)
set_tests_properties(resume.moduli.np1.g0 PROPERTIES TIMEOUT 900 PROCESSORS 2 LABELS resume)
# tools/paper_study.sh killed in its cycle and run again (sweep.sh resumes
# the cycle): the same data files (unittest/resume/check_paper_study.sh)
add_test(NAME resume.paper_study
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume/check_paper_study.sh $<TARGET_FILE:lmp>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/resume/paper_study 10)
set_tests_properties(resume.paper_study PROPERTIES TIMEOUT 900 PROCESSORS 2 LABELS resume)
