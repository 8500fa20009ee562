# Stability limits behind the time-step advisor, energy ledger and guards.
granwave_kernel_test(test_stability_kernel test_stability_kernel.cpp)

# fix energy/ledger: balance residual, step work, restart, MPI
granwave_deck_check(fix_energy_ledger check_energy_ledger.py ${PROJECT_SOURCE_DIR}/inputs)

# fix stability/guard: runs that go bad stop with an ERROR naming step, atom, cause
function(guard_error name regex)
  granwave_error_test(stability_guard_${name} stability_guard.lmp "${regex}" ${ARGN})
endfunction()
guard_error(dt_beyond_limit
            "energy grows without a source at step 10: .* fastest atom [0-9]+; likely cause: time step 8e-06 too large"
            -var dt 8e-6)
guard_error(overlap_dt_beyond_limit
            "overlap of atoms [0-9]+ and [0-9]+ is 0.1[0-9]* of the smaller radius \\(limit 0.1\\) at step 14; likely cause: time step 8e-06"
            -var dt 8e-6 -var every 1 -var guardargs "overlap 0.1" -var Y 1e8)
guard_error(heavy_damping
            "energy grows without a source at step [0-9]+: .*likely cause: time step 1e-06 too large"
            -var dt 1e-6 -var gamma_n 1e5 -var gamma_s 1e5)
guard_error(pulse_half_diameter
            "overlap of atoms [0-9]+ and [0-9]+ is .* at step 0; dt = 5e-07 is below the stable estimate .*check the load"
            -var A 5e-4 -var dt 5e-7)
# atoms lost between two checks: the guard's ERROR, not LAMMPS's "Lost atoms"
guard_error(lost_between_checks
            "atom [0-9]+ left the box at step 10, between two checks \\(every 200 steps\\); likely cause: time step 2e-05 too large"
            -var dt 2e-5 -var every 200)
guard_error(unknown_keyword "unknown keyword foo" -var guardargs foo)
guard_error(no_such_ledger "fix ID nosuch does not exist" -var guardargs "energy nosuch 0.1")
guard_error(bad_every "N 0: must be > 0" -var every 0)
granwave_deck_check(fix_stability_guard check_stability_guard.py ${PROJECT_SOURCE_DIR}/inputs)

# Extreme cases: Y = 1e12 Pa, zero gravity, open gaps, single row / column,
# one atom, empty groups (physics checked) ...
granwave_deck_check(extreme_cases check_extreme.py ${PROJECT_SOURCE_DIR}/inputs)
# ... and the ones that must stop with a clear ERROR
granwave_error_test(extreme_atoms_leaving_box extreme.lmp "Lost atoms: original 2 current"
                    -var case lost)
granwave_error_test(extreme_nonfinite_velocity extreme.lmp
                    "non-finite position or velocity of atom 2 at step 0" -var case nonfinite)
