# fix wall/drive: analytic drive kernel, LAMMPS behaviour, restart, MPI, bad input.
granwave_kernel_test(test_wall_drive_kernel)
granwave_lammps_test(test_fix_wall_drive)
granwave_lammps_test_np2(test_fix_wall_drive)
granwave_deck_check(wall_drive_restart_and_mpi check_wall_drive.py)
# 1e400: the fix's own check, or LAMMPS's range check in utils::numeric (4 Feb 2025)
granwave_error_cases(wall_drive_error wall_drive_bad.lmp
    "missing_args|Illegal fix wall/drive command|fixargs=wall wall/drive x sine 1e-5"
    "no_amplitude|Illegal fix wall/drive command|fixargs=wall wall/drive x step"
    "bad_dim|unknown dimension w|fixargs=wall wall/drive w step 1e-5"
    "z_in_2d|cannot drive z in a 2d|fixargs=wall wall/drive z step 1e-5"
    "bad_shape|unknown drive square|fixargs=wall wall/drive x square 1e-5"
    "bad_number|Expected floating point|fixargs=wall wall/drive x step abc"
    "zero_freq|frequency must be > 0|fixargs=wall wall/drive x sine 1e-5 0"
    "huge_freq|frequency must be > 0 and finite, not 1e400\\|number 1e400 .* out of range|fixargs=wall wall/drive x sine 1e-5 1e400"
    "huge_amplitude|amplitude must be finite, not 1e400\\|number 1e400 .* out of range|fixargs=wall wall/drive x sine 1e400 100"
    "unresolved_freq|period of .* s is shorter than two timesteps|fixargs=wall wall/drive x sine 1e-7 1e300"
    "bad_keyword|unknown keyword phase|fixargs=wall wall/drive x step 1e-5 phase 1"
    "start_no_value|start needs a value|fixargs=wall wall/drive x step 1e-5 start"
    "start_negative|start must be >= 0|fixargs=wall wall/drive x sine 1e-5 100 start -0.001"
    "unknown_group|Could not find fix group ID|fixargs=nogroup wall/drive x step 1e-5"
    "periodic|non-periodic boundary|fixargs=wall wall/drive x step 1e-5|bx=p")
