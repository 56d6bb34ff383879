# Runs lmp on a small input (serially, or with -DMPIEXEC=... -DNP=n) and
# checks the "FIBERFRIC <name> = <value>" lines it prints against expected
# values passed as -DEXPECT_<name>=<value>, to relative TOL (default 1e-9).
#   cmake -DLMP=... -DINPUT=... -DWORKDIR=... [-DMPIEXEC=... -DNP=2]
#         -DEXPECT_ebond=... -P check_lmp_output.cmake
if(NOT TOL)
  set(TOL 1e-9)
endif()
file(MAKE_DIRECTORY ${WORKDIR})
set(cmd ${LMP} -in ${INPUT} -log ${WORKDIR}/log.lammps -nocite)
if(MPIEXEC)
  set(cmd ${MPIEXEC} --allow-run-as-root --oversubscribe -np ${NP} ${cmd})
endif()
execute_process(COMMAND ${cmd} WORKING_DIRECTORY ${WORKDIR}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lmp failed (${rc}):\n${out}\n${err}")
endif()

get_cmake_property(vars VARIABLES)
set(nchecked 0)
foreach(var ${vars})
  if(var MATCHES "^EXPECT_(.+)$")
    set(name ${CMAKE_MATCH_1})
    set(expected ${${var}})
    string(REGEX MATCHALL "FIBERFRIC ${name} = [^\n]*" lines "${out}")
    list(LENGTH lines nlines)
    if(nlines EQUAL 0)
      message(FATAL_ERROR "lmp printed no 'FIBERFRIC ${name} = ' line:\n${out}")
    endif()
    foreach(line ${lines})
      string(REGEX REPLACE "^FIBERFRIC ${name} = " "" value "${line}")
      # |value - expected| <= TOL*|expected| with cmake's math on scaled values:
      # compare in a tiny helper since cmake has no floating point math
      execute_process(COMMAND awk "BEGIN{v=${value}; e=${expected}; d=v-e; if(d<0)d=-d;
                                  a=e; if(a<0)a=-a; exit !(d <= ${TOL}*a + 1e-300)}"
                      RESULT_VARIABLE bad)
      if(bad)
        message(FATAL_ERROR "${name} = ${value}, expected ${expected} (rel. tol. ${TOL})")
      endif()
      message(STATUS "${name} = ${value} (expected ${expected}): ok")
      math(EXPR nchecked "${nchecked} + 1")
    endforeach()
  endif()
endforeach()
if(nchecked EQUAL 0)
  message(FATAL_ERROR "nothing checked: pass -DEXPECT_<name>=<value>")
endif()
