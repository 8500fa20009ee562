# fix gear5: kernel orders, in-LAMMPS physics, constraints, restart, MPI,
# bad input.
granwave_kernel_test(test_gear5_kernel)
granwave_kernel_test(test_gear5_atoms)
if(TARGET granwave_avx2)
  target_link_libraries(test_gear5_atoms PRIVATE granwave_avx2)
endif()
granwave_lammps_test(test_fix_gear5)
granwave_lammps_test_np2(test_fix_gear5)
add_test(NAME fix_gear5_scene_restart_sort_mpi
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_gear5_scene.py ${GRANWAVE_LMP}
                 ${CMAKE_CURRENT_SOURCE_DIR}/decks/gear5_scene.lmp ${GRANWAVE_MPIRUN})
set_tests_properties(fix_gear5_scene_restart_sort_mpi PROPERTIES PROCESSORS 2)

# bad input: each must stop with an ERROR line naming the problem
granwave_error_cases(fix_gear5 gear5_bad.lmp
    "unknown_keyword|unknown keyword foo|args=foo"
    "constrain_missing|constrain needs a group and dimensions|args=constrain bottom"
    "unknown_group|group nosuch does not exist|args=constrain nosuch y"
    "bad_dims|constrain dimensions xw|args=constrain bottom xw"
    "c0_missing|c0 needs a value|args=c0"
    "bad_c0|c0 0.15: use 3/20 or 3/16|args=c0 0.15"
    "z_in_2d|cannot constrain z for a 2d simulation|args=constrain bottom yz|dim=2"
    "gravity_missing|gravity needs the ID of a fix gravity|args=gravity"
    "gravity_unknown|gravity fix nosuch does not exist|args=gravity nosuch"
    "gravity_not_gravity|gravity fix g is a fix gear5, not a fix gravity|args=gravity g"
    # a fix gravity that still applies its own force would count it twice
    "gravity_not_disabled|fix grav applies its force itself.*define it with the keyword disable|args=gravity grav|grav=vector 0 -1 0"
    # a second integrator of the same atoms (LAMMPS only warns); of others, fine
    "integrated_twice|Fix gear5 g: fix nve nve also integrates 1 of its atoms|other=fix nve all nve")
add_test(NAME fix_gear5_other_integrator
         COMMAND ${GRANWAVE_LMP} -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/gear5_bad.lmp -log none
                 -var args "gravity grav" -var other "fix nve top nve")
set_tests_properties(fix_gear5_other_integrator PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR|WARNING: Fix gear5|more than once"
                     PASS_REGULAR_EXPRESSION "Loop time")
# a disabled fix gravity that no fix gear5 applies: a warning, only then
add_test(NAME fix_gear5_gravity_unused
         COMMAND ${GRANWAVE_LMP} -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/gear5_bad.lmp -log none)
set_tests_properties(fix_gear5_gravity_unused PROPERTIES PASS_REGULAR_EXPRESSION
  "WARNING: Fix gear5 g: fix grav applies no force \\(keyword disable\\) and no fix gear5 adds")
add_test(NAME fix_gear5_gravity_used
         COMMAND ${GRANWAVE_LMP} -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/gear5_bad.lmp -log none
                 -var args "gravity grav")
# ... and the weight acted: one step of g = 1 from rest, dt = 0.005 (lj)
set_tests_properties(fix_gear5_gravity_used PROPERTIES FAIL_REGULAR_EXPRESSION "WARNING: Fix gear5|ERROR"
                     PASS_REGULAR_EXPRESSION "after one step: vy of the bottom atom -0.005\n")
# restarts of earlier per-atom layouts: an error, not garbage
granwave_error_cases(fix_gear5 gear5_old_restart.lmp
    "old_layout_restart_2d|restart record of 14 values is not the 2d layout|dim=2"
    "old_layout_restart_3d|restart record of 14 values is not the 3d layout|dim=3"
    "layout2_restart_2d|restart record of 12 values is not the 2d layout|layout=2|dim=2"
    "layout2_restart_3d|restart record of 15 values is not the 3d layout|layout=2|dim=3")
