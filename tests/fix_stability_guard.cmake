# fix stability/guard: the stability limits behind its time-step advice
# (test_stability_kernel, also the ledger's trapezoidal rule); runs that go
# bad stop with an ERROR naming step, atom, cause
granwave_kernel_test(test_stability_kernel)
granwave_error_cases(stability_guard stability_guard.lmp
    "dt_beyond_limit|energy grows without a source at step 10: .* fastest atom [0-9]+; likely cause: time step 8e-06 too large|dt=8e-6"
    "overlap_dt_beyond_limit|overlap of atoms [0-9]+ and [0-9]+ is 0.1[0-9]* of the smaller radius \\(limit 0.1\\) at step 14; likely cause: time step 8e-06|dt=8e-6|every=1|guardargs=overlap 0.1|Y=1e8"
    "heavy_damping|energy grows without a source at step [0-9]+: .*likely cause: time step 1e-06 too large|dt=1e-6|gamma_n=1e5|gamma_s=1e5"
    "pulse_half_diameter|overlap of atoms [0-9]+ and [0-9]+ is .* at step 0; dt = 5e-07 is below the stable estimate .*check the load|A=5e-4|dt=5e-7"
    # atoms lost between two checks: the guard's ERROR, not LAMMPS's "Lost atoms"
    "lost_between_checks|atom [0-9]+ left the box at step 10, between two checks \\(every 200 steps\\); likely cause: time step 2e-05 too large|dt=2e-5|every=200"
    "unknown_keyword|unknown keyword foo|guardargs=foo"
    "no_such_ledger|fix ID nosuch does not exist|guardargs=energy nosuch 0.1"
    "bad_every|N 0: must be > 0|every=0")
granwave_deck_check(fix_stability_guard check_stability_guard.py ${PROJECT_SOURCE_DIR}/inputs)
