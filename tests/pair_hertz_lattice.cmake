# pair_style hertz/lattice: kernel, in-process physics and stock cross-checks,
# MPI and restart checks with the launcher, bad input.
granwave_kernel_test(test_hertz_kernel test_hertz_kernel.cpp)

granwave_lammps_test(test_pair_hertz_lattice test_pair_hertz_lattice.cpp)
target_compile_definitions(test_pair_hertz_lattice PRIVATE
                           GRANWAVE_DECKS="${CMAKE_CURRENT_SOURCE_DIR}/decks")
granwave_lammps_test_np2(test_pair_hertz_lattice)
