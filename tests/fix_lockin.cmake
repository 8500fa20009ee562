# fix lockin: the least-squares kernels (with fix front/speed's line fit)
# and the acceleration from a displacement against Simpson, LAMMPS
# behaviour serial and np 2, a driven packing's restart, sparse sampling
# and displace against every step, bad input.
granwave_kernel_test(test_lsq_kernel)
granwave_lammps_test(test_fix_lockin)
granwave_lammps_test_np2(test_fix_lockin)
granwave_deck_check(diagnostics_lockin check_diagnostics.py lockin ${PROJECT_SOURCE_DIR}/inputs)
# bad input: one clear ERROR per case (tests/decks/diagnostics_bad.lmp)
granwave_error_cases(diagnostics_error diagnostics_bad.lmp
    "lockin_args|expected FREQ|cmd=fix l all lockin"
    "lockin_freq|FREQ must be > 0|cmd=fix l all lockin -5"
    "lockin_number|Expected floating point|cmd=fix l all lockin abc"
    "lockin_start|start must be >= 0|cmd=fix l all lockin 100 start -1"
    "lockin_missing|missing value for start|cmd=fix l all lockin 100 start"
    "lockin_accel|accel v_a: must be f_ID|cmd=fix l all lockin 100 accel v_a"
    "lockin_no_fix|fix nope does not exist|cmd=fix l all lockin 100 accel f_nope"
    "lockin_no_array|fix nve has no per-atom array|cmd=fix l all lockin 100 accel f_nve"
    "lockin_signal|signal v_a: must be c_ID or f_ID|cmd=fix l all lockin 100 signal v_a"
    "lockin_twice|accel, signal or displace given twice|cmd=fix l all lockin 100 accel f_nve signal c_pe"
    "lockin_displace_twice|accel, signal or displace given twice|cmd=fix l all lockin 100 displace c_pe signal c_pe"
    "lockin_displace|displace v_a: must be c_ID or f_ID|cmd=fix l all lockin 100 displace v_a"
    "lockin_no_compute|compute nope does not exist|cmd=fix l all lockin 100 signal c_nope"
    "lockin_scalar_compute|compute thermo_pe has no per-atom array|cmd=fix l all lockin 100 signal c_thermo_pe"
    "lockin_period|shorter than three samples .*every 1 timesteps|cmd=fix l all lockin 2e4"
    "lockin_two_samples|shorter than three samples .*every 1 timesteps|cmd=fix l all lockin 16666.6666667"
    "lockin_keyword_last|unknown keyword foo|cmd=fix l all lockin 100 foo"
    "lockin_every|every 0: must be >= 1|cmd=fix l all lockin 100 every 0"
    "lockin_every_slow|shorter than three samples .*every 200 timesteps.*sample more often|cmd=fix l all lockin 100 every 200"
    "lockin_keyword|unknown keyword phase|cmd=fix l all lockin 100 phase 1"
    "lockin_driven|3 of its atoms are driven by fix wall/drive d, and f/m is not their acceleration|pre=fix d three wall/drive x step 1e-7|cmd=fix l all lockin 100")
