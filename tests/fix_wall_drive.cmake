# fix wall/drive: analytic drive kernel, LAMMPS behaviour, restart, MPI, bad input.
granwave_kernel_test(test_wall_drive_kernel test_wall_drive_kernel.cpp)
granwave_lammps_test(test_fix_wall_drive test_fix_wall_drive.cpp)
granwave_lammps_test_np2(test_fix_wall_drive)
granwave_deck_check(wall_drive_restart_and_mpi check_wall_drive.py)
granwave_error_cases(wall_drive_error wall_drive_bad.lmp fixargs
    "missing_args|wall wall/drive x sine 1e-5|Illegal fix wall/drive command"
    "no_amplitude|wall wall/drive x step|Illegal fix wall/drive command"
    "bad_dim|wall wall/drive w step 1e-5|unknown dimension w"
    "z_in_2d|wall wall/drive z step 1e-5|cannot drive z in a 2d"
    "bad_shape|wall wall/drive x square 1e-5|unknown drive square"
    "bad_number|wall wall/drive x step abc|Expected floating point"
    "zero_freq|wall wall/drive x sine 1e-5 0|frequency must be > 0"
    "bad_keyword|wall wall/drive x step 1e-5 phase 1|unknown keyword phase"
    "start_no_value|wall wall/drive x step 1e-5 start|start needs a value"
    "unknown_group|nogroup wall/drive x step 1e-5|Could not find fix group ID")
granwave_error_test(wall_drive_error_periodic wall_drive_bad.lmp "non-periodic boundary"
                    -var fixargs "wall wall/drive x step 1e-5" -var bx p)
