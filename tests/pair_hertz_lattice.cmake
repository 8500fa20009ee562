# pair_style hertz/lattice: kernel, in-process physics and stock cross-checks,
# MPI and restart checks with the launcher, bad input.
granwave_kernel_test(test_hertz_kernel test_hertz_kernel.cpp)
