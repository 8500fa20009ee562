# pair_style hertz/lattice: kernel, in-process physics and stock cross-checks,
# MPI and restart checks with the launcher, bad input.
granwave_kernel_test(test_hertz_kernel)
granwave_kernel_test(test_hertz_bonds)
granwave_kernel_test(test_cell_list)
if(TARGET granwave_avx2)
  target_link_libraries(test_hertz_bonds PRIVATE granwave_avx2)
endif()

granwave_lammps_test(test_pair_hertz_lattice)
target_compile_definitions(test_pair_hertz_lattice PRIVATE
                           GRANWAVE_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks")
granwave_lammps_test_np2(test_pair_hertz_lattice)

# launcher runs: serial = np2, restart continuity and frozen topology
foreach(mode mpi restart)
  add_test(NAME pair_hertz_lattice_${mode}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_pair_hertz_lattice.py ${mode}
                   ${GRANWAVE_LMP} ${CMAKE_CURRENT_SOURCE_DIR}/decks ${GRANWAVE_MPIRUN})
  set_tests_properties(pair_hertz_lattice_${mode} PROPERTIES PROCESSORS 2)
endforeach()

# bad input, each a clear ERROR: the small deck with one index variable changed
granwave_error_cases(pair_hertz_lattice hertz_lattice_bad.lmp
    "coeff_missing|Incorrect args for pair coeff|coeffs=* * 1e8 2e4"
    "coeff_extra|Incorrect args for pair coeff|coeffs=* * 1e8 2e4 1e4 1"
    "negative_Y|Y must be > 0|coeffs=* * -1e8 2e4 1e4"
    "absurd_Y|Y = 1e.300 is above 1e.14 .si units., 1e14 Pa, stiffer than any solid|coeffs=* * 1e300 2e4 1e4"
    "negative_gamma_n|gamma_n, gamma_s must be >= 0|coeffs=* * 1e8 -2 1"
    "negative_gamma_s|gamma_n, gamma_s must be >= 0|coeffs=* * 1e8 2 -1"
    "unknown_keyword|Unknown pair_style hertz/lattice keyword: cutoff|pairopts=cutoff 1"
    "missing_value|missing value for tolerance|pairopts=tolerance"
    "negative_tolerance|tolerance -0.1: must be >= 0|pairopts=tolerance -0.1"
    "bad_tolerance|Expected floating point|pairopts=tolerance abc"
    "bad_unbonded|unbonded stop: must be warn or error|pairopts=unbonded stop"
    "negative_check|check -5: must be in 0..2147483647|pairopts=check -5"
    "huge_check|check 3000000000: must be in 0..2147483647|pairopts=check 3000000000"
    "unknown_last_keyword|Unknown pair_style hertz/lattice keyword: foo|pairopts=foo"
    "atomic|requires atom attributes radius and rmass|atomstyle=atomic|attrs=mass 1 1.3e-6"
    "no_ghost_velocity|use comm_modify vel yes|ghostvel=no"
    "no_atom_map|requires an atom map|atommap=atom_modify sort 0 0"
    "too_many_partners|more than 12 partners|pairopts=tolerance 1.5"
    "topology_unfixed|its topology fix HERTZ_LATTICE_BONDS was deleted|after=unfix HERTZ_LATTICE_BONDS")

# the falling sphere of the test lattice touches an unbonded one at step 120
granwave_error_cases(pair_hertz_lattice_unbonded hertz_lattice_run.lmp
    "error|1 non-bonded pairs in contact at step 120|out=unbonded_error|n1=200|pairopts=unbonded error check 10")

# another tolerance once the topology is frozen (same process, then after
# read_restart): the bonds stay, with a WARNING each time; none for the same
foreach(case "changed|0.2" "same|0.05")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 tol)
  set(rundir ${CMAKE_CURRENT_BINARY_DIR}/runs/pair_hertz_lattice_tolerance_${name})
  file(MAKE_DIRECTORY ${rundir})
  add_test(NAME pair_hertz_lattice_tolerance_${name}
           COMMAND ${GRANWAVE_LMP} -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/hertz_lattice_retolerance.lmp
                   -log none -var inputs ${PROJECT_SOURCE_DIR}/inputs -var tol ${tol})
  set_tests_properties(pair_hertz_lattice_tolerance_${name} PROPERTIES WORKING_DIRECTORY ${rundir})
endforeach()
set_tests_properties(pair_hertz_lattice_tolerance_changed PROPERTIES PASS_REGULAR_EXPRESSION
  "tolerance 0.2 is not the 0.05 the topology was frozen with.*Reading restart file.*tolerance 0.2 is not the 0.05")
set_tests_properties(pair_hertz_lattice_tolerance_same PROPERTIES
  FAIL_REGULAR_EXPRESSION "WARNING: Pair hertz/lattice: tolerance|ERROR" PASS_REGULAR_EXPRESSION "Loop time")

# its forces as data (tests/data/hertz_lattice_forces.txt, as upstream's
# force-style YAML): a change of the force law shows as a failure and, after
# --record, as the diff of that file.
granwave_deck_check(pair_hertz_lattice_reference_forces check_reference_forces.py)
