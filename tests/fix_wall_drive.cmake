# fix wall/drive: analytic drive kernel, LAMMPS behaviour, restart, MPI, bad input.
granwave_kernel_test(test_wall_drive_kernel test_wall_drive_kernel.cpp)
granwave_lammps_test(test_fix_wall_drive test_fix_wall_drive.cpp)
granwave_lammps_test_np2(test_fix_wall_drive)
add_test(NAME wall_drive_restart_and_mpi
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_wall_drive.py)
set_tests_properties(wall_drive_restart_and_mpi PROPERTIES PROCESSORS 2
  ENVIRONMENT "GRANWAVE_LMP=$<TARGET_FILE:lmp_granwave>;GRANWAVE_MPIRUN=${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe")
foreach(case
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
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 fixargs)
  list(GET fields 2 regex)
  granwave_error_test(wall_drive_error_${name} wall_drive_bad.lmp "${regex}" -var fixargs "${fixargs}")
endforeach()
granwave_error_test(wall_drive_error_periodic wall_drive_bad.lmp "non-periodic boundary"
                    -var fixargs "wall wall/drive x step 1e-5" -var bx p)
