# fix gear5: kernel orders, in-LAMMPS physics, constraints, restart, MPI,
# bad input.
granwave_kernel_test(gear5_kernel_test gear5_kernel_test.cpp)
granwave_lammps_test(fix_gear5_test fix_gear5_test.cpp)
granwave_lammps_test_np2(fix_gear5_test)
add_test(NAME fix_gear5_scene_restart_sort_mpi
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_gear5_scene.py ${GRANWAVE_LMP}
                 ${CMAKE_CURRENT_SOURCE_DIR}/decks/gear5_scene.lmp ${GRANWAVE_MPIRUN})
set_tests_properties(fix_gear5_scene_restart_sort_mpi PROPERTIES PROCESSORS 2)
