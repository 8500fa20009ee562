# granwave test suite: GoogleTest binaries (kernels without LAMMPS, LAMMPS
# in-process through its library API) and LAMMPS-deck tests run with the
# launcher, serial and under mpirun. One module per style or area
# (tests/<area>.cmake) lists all its tests; the files are arranged by kind:
#   unit/    GoogleTest of the header-only kernels, no LAMMPS (test_*.cpp)
#   lammps/  GoogleTest of the styles in an in-process LAMMPS (test_*.cpp)
#   checks/  deck checkers run with the launcher (check_*.py, deckcheck.py)
#            and the error runner (expect_error.sh)
#   decks/   LAMMPS input decks of the tests
#   data/    data and restart files the decks read

set(GRANWAVE_LMP $<TARGET_FILE:lmp_granwave>)

# The lmp of the LAMMPS granwave is built with (Debian: /usr/bin/lmp; an
# install: <prefix>/bin/lmp), and whether it has the PLUGIN package: then
# it is upstream's loader, and the suite runs granwaveplugin.so through it.
get_filename_component(_lammps_up3 "${LAMMPS_DIR}/../../.." ABSOLUTE)
get_filename_component(_lammps_up4 "${LAMMPS_DIR}/../../../.." ABSOLUTE)
unset(GRANWAVE_LAMMPS_LMP CACHE)
find_program(GRANWAVE_LAMMPS_LMP lmp PATHS ${_lammps_up3}/bin ${_lammps_up4}/bin NO_DEFAULT_PATH)
set(GRANWAVE_UPSTREAM_LMP "")
if(GRANWAVE_LAMMPS_LMP)
  execute_process(COMMAND ${GRANWAVE_LAMMPS_LMP} -h OUTPUT_VARIABLE _lmp_help ERROR_QUIET
                  RESULT_VARIABLE _lmp_rc)
  string(REGEX MATCH "Installed packages:[^\n]*\n[^\n]*\n([A-Z0-9 -]*\n)*" _packages "${_lmp_help}")
  if(_packages MATCHES "(^|[ \n])PLUGIN([ \n]|$)")
    set(GRANWAVE_UPSTREAM_LMP ${GRANWAVE_LAMMPS_LMP})
  endif()
endif()
message(STATUS "granwave tests: lmp of this LAMMPS ${GRANWAVE_LAMMPS_LMP}; upstream loader "
        "(PLUGIN): ${GRANWAVE_UPSTREAM_LMP}")
set(GRANWAVE_MPIRUN ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
find_program(PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

# Kernel tests: header-only physics, no LAMMPS (unit/NAME.cpp).
function(granwave_kernel_test name)
  add_executable(${name} unit/${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE GTest::gtest_main Eigen3::Eigen)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# In-process LAMMPS tests (lammps/NAME.cpp, with lammps_fixture.h): every
# style registered.
add_library(granwave_testlib OBJECT lammps/lammps_fixture.cpp ${PROJECT_SOURCE_DIR}/src/launcher/launcher_plugin.cpp)
target_include_directories(granwave_testlib PUBLIC lammps)
target_link_libraries(granwave_testlib PUBLIC granwave_styles LAMMPS::lammps GTest::gtest
                      ${CMAKE_DL_LIBS})

function(granwave_lammps_test name)
  add_executable(${name} lammps/${name}.cpp ${GRANWAVE_OBJECTS})
  target_link_libraries(${name} PRIVATE granwave_testlib)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# The same binary on two MPI ranks.
function(granwave_lammps_test_np2 name)
  add_test(NAME ${name}_np2 COMMAND ${GRANWAVE_MPIRUN} -np 2 $<TARGET_FILE:${name}>)
  set_tests_properties(${name}_np2 PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PROCESSORS 2)
endfunction()

# A python checker (checks/check_*.py, using checks/deckcheck.py) that runs the
# launcher on decks, serial and on 2 ranks: deckcheck finds both through the
# environment.
function(granwave_deck_check name script)
  add_test(NAME ${name} COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES PROCESSORS 2 ENVIRONMENT
    "GRANWAVE_LMP=$<TARGET_FILE:lmp_granwave>;GRANWAVE_MPIRUN=${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe")
endfunction()

# Bad input, one table per deck: each case "name|regex|var=value|..." runs
# decks/DECK (a path relative to decks/) with -var var value for each pair,
# as test PREFIX_name. It must stop with an "ERROR:" line matching regex and
# a non-zero exit, and must not crash (checks/expect_error.sh checks all
# three). Each runs in its own build directory, so nothing is written into
# the source tree; decks find decks/ (and data/ beside it) and inputs/
# through -var decks and -var inputs. A regex may hold ';'; an alternative
# is written '\\|' (a bare '|' separates fields), for messages that differ
# between LAMMPS versions.
function(granwave_error_cases prefix deck)
  if(ARGC LESS 3)
    message(FATAL_ERROR "granwave_error_cases(${prefix} ${deck}): no cases")
  endif()
  math(EXPR last "${ARGC} - 1")
  foreach(k RANGE 2 ${last})
    # fields one by one: a list would split the regex at its ';'
    string(REPLACE "\\|" "<alt>" rest "${ARGV${k}}|")
    set(fields_seen 0)
    set(vars)
    while(NOT rest STREQUAL "")
      string(FIND "${rest}" "|" bar)
      string(SUBSTRING "${rest}" 0 ${bar} field)
      math(EXPR bar "${bar} + 1")
      string(SUBSTRING "${rest}" ${bar} -1 rest)
      if(fields_seen EQUAL 0)
        set(name "${field}")
      elseif(fields_seen EQUAL 1)
        string(REPLACE "<alt>" "|" regex "${field}")
      else()
        string(FIND "${field}" "=" eq)
        if(eq LESS 1)
          message(FATAL_ERROR "${prefix}_${name}: '${field}' is not var=value")
        endif()
        string(SUBSTRING "${field}" 0 ${eq} var)
        math(EXPR eq "${eq} + 1")
        string(SUBSTRING "${field}" ${eq} -1 value)
        list(APPEND vars -var ${var} "${value}")
      endif()
      math(EXPR fields_seen "${fields_seen} + 1")
    endwhile()
    if(fields_seen LESS 2)
      message(FATAL_ERROR "${prefix}: case '${ARGV${k}}' needs name|regex")
    endif()
    set(rundir ${CMAKE_CURRENT_BINARY_DIR}/runs/${prefix}_${name})
    file(MAKE_DIRECTORY ${rundir})
    add_test(NAME ${prefix}_${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checks/expect_error.sh "${regex}" ${GRANWAVE_LMP}
                     -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/${deck} -log none
                     -var decks ${CMAKE_CURRENT_SOURCE_DIR}/decks
                     -var inputs ${PROJECT_SOURCE_DIR}/inputs ${vars})
    set_tests_properties(${prefix}_${name} PROPERTIES WORKING_DIRECTORY ${rundir})
    # the same through upstream's loader; not the launcher's own cases, nor
    # decks that `clear` (upstream's clear unloads every plugin). Unbuffered
    # (stdbuf): the main of 29 Sep 2021 calls MPI_Abort on an "ERROR on proc"
    # without flushing stdout, so into a pipe that line would be lost
    file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/decks/${deck} _clears REGEX "^[ \t]*clear([ \t]|$)")
    if(GRANWAVE_UPSTREAM_LMP AND NOT prefix MATCHES "^launcher" AND NOT _clears)
      add_test(NAME ${prefix}_${name}_upstream
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checks/expect_error.sh "${regex}"
                       stdbuf -o0 ${GRANWAVE_UPSTREAM_LMP}
                       -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/plugin_scene.lmp
                       -log none -var plugin $<TARGET_FILE:granwaveplugin>
                       -var wrapped ${CMAKE_CURRENT_SOURCE_DIR}/decks/${deck}
                       -var decks ${CMAKE_CURRENT_SOURCE_DIR}/decks
                       -var inputs ${PROJECT_SOURCE_DIR}/inputs ${vars})
      set_tests_properties(${prefix}_${name}_upstream PROPERTIES WORKING_DIRECTORY ${rundir})
    endif()
  endforeach()
endfunction()

# each module's tests carry its name as a ctest label: ctest -L fix_gear5
file(GLOB GRANWAVE_TEST_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(module ${GRANWAVE_TEST_MODULES})
  get_property(before DIRECTORY PROPERTY TESTS)
  include(${module})
  get_property(added DIRECTORY PROPERTY TESTS)
  if(before)
    list(REMOVE_ITEM added ${before})
  endif()
  get_filename_component(label ${module} NAME_WE)
  if(added)
    set_tests_properties(${added} PROPERTIES LABELS ${label})
  endif()
endforeach()
