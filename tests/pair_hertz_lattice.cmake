# pair_style hertz/lattice: kernel, in-process physics and stock cross-checks,
# MPI and restart checks with the launcher, bad input.
granwave_kernel_test(test_hertz_kernel test_hertz_kernel.cpp)

granwave_lammps_test(test_pair_hertz_lattice test_pair_hertz_lattice.cpp)
target_compile_definitions(test_pair_hertz_lattice PRIVATE
                           GRANWAVE_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks")
granwave_lammps_test_np2(test_pair_hertz_lattice)

# launcher runs: serial = np2, restart continuity and frozen topology
foreach(mode mpi restart)
  add_test(NAME pair_hertz_lattice_${mode}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_pair_hertz_lattice.py ${mode}
                   ${GRANWAVE_LMP} ${CMAKE_CURRENT_SOURCE_DIR}/decks ${GRANWAVE_MPIRUN})
  set_tests_properties(pair_hertz_lattice_${mode} PROPERTIES PROCESSORS 2)
endforeach()

# bad input, each a clear ERROR
set(bad hertz_lattice_bad.lmp)
set(nolog -log none)    # keep tests/decks clean
granwave_error_test(pair_hertz_lattice_coeff_missing ${bad} "Incorrect args for pair coeff"
                    -var coeffs "* * 1e8 2e4" ${nolog})
granwave_error_test(pair_hertz_lattice_coeff_extra ${bad} "Incorrect args for pair coeff"
                    -var coeffs "* * 1e8 2e4 1e4 1" ${nolog})
granwave_error_test(pair_hertz_lattice_negative_Y ${bad} "Y must be > 0"
                    -var coeffs "* * -1e8 2e4 1e4" ${nolog})
granwave_error_test(pair_hertz_lattice_negative_gamma_n ${bad} "gamma_n, gamma_s must be >= 0"
                    -var coeffs "* * 1e8 -2e4 1e4" ${nolog})
granwave_error_test(pair_hertz_lattice_negative_gamma_s ${bad} "gamma_n, gamma_s must be >= 0"
                    -var coeffs "* * 1e8 2e4 -1e4" ${nolog})
granwave_error_test(pair_hertz_lattice_unknown_keyword ${bad}
                    "Unknown pair_style hertz/lattice keyword: cutoff" -var pairopts "cutoff 1" ${nolog})
granwave_error_test(pair_hertz_lattice_missing_value ${bad} "missing value for tolerance"
                    -var pairopts "tolerance" ${nolog})
granwave_error_test(pair_hertz_lattice_negative_tolerance ${bad} "tolerance -0.1: must be >= 0"
                    -var pairopts "tolerance -0.1" ${nolog})
granwave_error_test(pair_hertz_lattice_bad_tolerance ${bad} "Expected floating point"
                    -var pairopts "tolerance abc" ${nolog})
granwave_error_test(pair_hertz_lattice_bad_unbonded ${bad} "unbonded stop: must be warn or error"
                    -var pairopts "unbonded stop" ${nolog})
granwave_error_test(pair_hertz_lattice_negative_check ${bad} "check -5: must be >= 0"
                    -var pairopts "check -5" ${nolog})
granwave_error_test(pair_hertz_lattice_atomic ${bad} "requires atom attributes radius and rmass"
                    -var atomstyle atomic -var attrs "mass 1 1.3e-6" ${nolog})
granwave_error_test(pair_hertz_lattice_no_ghost_velocity ${bad} "use comm_modify vel yes"
                    -var ghostvel no ${nolog})
granwave_error_test(pair_hertz_lattice_no_atom_map ${bad} "requires an atom map"
                    -var atommap "atom_modify sort 0 0" ${nolog})
granwave_error_test(pair_hertz_lattice_too_many_partners ${bad} "more than 12 partners"
                    -var pairopts "tolerance 1.5" ${nolog})
# the falling sphere of the test lattice touches an unbonded one at step 120
granwave_error_test(pair_hertz_lattice_unbonded_error hertz_lattice_run.lmp
                    "1 non-bonded pairs in contact at step 120"
                    -var decks . -var out unbonded_error -var n1 200
                    -var pairopts "unbonded error check 10" ${nolog})
