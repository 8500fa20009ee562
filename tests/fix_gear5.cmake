# fix gear5: kernel orders, in-LAMMPS physics, constraints, restart, MPI,
# bad input.
granwave_kernel_test(gear5_kernel_test gear5_kernel_test.cpp)
