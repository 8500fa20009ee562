# granwave test suite: GoogleTest binaries (kernels without LAMMPS, LAMMPS
# in-process through its library API) and LAMMPS-deck tests run with the
# launcher, serial and under mpirun.

set(GRANWAVE_LMP $<TARGET_FILE:lmp_granwave>)
set(GRANWAVE_MPIRUN ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
find_program(PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

# Kernel tests: header-only physics, no LAMMPS.
function(granwave_kernel_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE GTest::gtest_main Eigen3::Eigen)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# In-process LAMMPS tests (see lammps_fixture.h): every style registered.
add_library(granwave_testlib OBJECT lammps_fixture.cpp ${PROJECT_SOURCE_DIR}/src/plugin.cpp)
target_link_libraries(granwave_testlib PUBLIC granwave_styles LAMMPS::lammps GTest::gtest
                      ${CMAKE_DL_LIBS})

function(granwave_lammps_test name)
  add_executable(${name} ${ARGN} ${GRANWAVE_OBJECTS})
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

# Bad input: the deck must stop with an "ERROR:" line matching REGEX and a
# non-zero exit, and must not crash (tests/expect_error.sh checks all three).
# Each runs in its own build directory, so nothing is written into the source
# tree; decks find tests/decks and inputs/ through -var decks and -var inputs.
function(granwave_error_test name deck regex)
  set(rundir ${CMAKE_CURRENT_BINARY_DIR}/runs/${name})
  file(MAKE_DIRECTORY ${rundir})
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh "${regex}" ${GRANWAVE_LMP}
                   -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/${deck} -log none
                   -var decks ${CMAKE_CURRENT_SOURCE_DIR}/decks
                   -var inputs ${PROJECT_SOURCE_DIR}/inputs ${ARGN})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${rundir})
endfunction()

# A python checker (tests/check_*.py, using tests/deckcheck.py) that runs the
# launcher on decks, serial and on 2 ranks: deckcheck finds both through the
# environment.
function(granwave_deck_check name script)
  add_test(NAME ${name} COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES PROCESSORS 2 ENVIRONMENT
    "GRANWAVE_LMP=$<TARGET_FILE:lmp_granwave>;GRANWAVE_MPIRUN=${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe")
endfunction()

# A table of bad-input cases for one deck: each case "name|value|regex" runs
# DECK with -var VAR value as test PREFIX_name (see granwave_error_test).
function(granwave_error_cases prefix deck var)
  foreach(case ${ARGN})
    string(REPLACE "|" ";" fields "${case}")
    list(GET fields 0 name)
    list(GET fields 1 value)
    list(GET fields 2 regex)
    granwave_error_test(${prefix}_${name} ${deck} "${regex}" -var ${var} "${value}")
  endforeach()
endfunction()

file(GLOB GRANWAVE_TEST_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(module ${GRANWAVE_TEST_MODULES})
  include(${module})
endforeach()
