# fix gear5: kernel orders, in-LAMMPS physics, constraints, restart, MPI,
# bad input.
granwave_kernel_test(gear5_kernel_test gear5_kernel_test.cpp)
granwave_lammps_test(fix_gear5_test fix_gear5_test.cpp)
granwave_lammps_test_np2(fix_gear5_test)
