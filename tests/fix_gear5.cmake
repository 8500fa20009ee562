# fix gear5: kernel orders, in-LAMMPS physics, constraints, restart, MPI,
# bad input.
granwave_kernel_test(test_gear5_kernel test_gear5_kernel.cpp)
granwave_kernel_test(test_gear5_atoms test_gear5_atoms.cpp)
if(TARGET granwave_avx2)
  target_link_libraries(test_gear5_atoms PRIVATE granwave_avx2)
endif()
granwave_lammps_test(test_fix_gear5 test_fix_gear5.cpp)
granwave_lammps_test_np2(test_fix_gear5)
add_test(NAME fix_gear5_scene_restart_sort_mpi
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_gear5_scene.py ${GRANWAVE_LMP}
                 ${CMAKE_CURRENT_SOURCE_DIR}/decks/gear5_scene.lmp ${GRANWAVE_MPIRUN})
set_tests_properties(fix_gear5_scene_restart_sort_mpi PROPERTIES PROCESSORS 2)

# bad input: each must stop with an ERROR line naming the problem
granwave_error_test(fix_gear5_unknown_keyword gear5_bad.lmp "unknown keyword foo" -var args foo)
granwave_error_test(fix_gear5_constrain_missing gear5_bad.lmp "constrain needs a group and dimensions"
                    -var args "constrain bottom")
granwave_error_test(fix_gear5_unknown_group gear5_bad.lmp "group nosuch does not exist"
                    -var args "constrain nosuch y")
granwave_error_test(fix_gear5_bad_dims gear5_bad.lmp "constrain dimensions xw"
                    -var args "constrain bottom xw")
granwave_error_test(fix_gear5_c0_missing gear5_bad.lmp "c0 needs a value" -var args c0)
granwave_error_test(fix_gear5_bad_c0 gear5_bad.lmp "c0 0.15: use 3/20 or 3/16" -var args "c0 0.15")
granwave_error_test(fix_gear5_z_in_2d gear5_bad.lmp "cannot constrain z for a 2d simulation"
                    -var args "constrain bottom yz" -var dim 2)
granwave_error_test(fix_gear5_gravity_missing gear5_bad.lmp "gravity needs the ID of a fix gravity"
                    -var args gravity)
granwave_error_test(fix_gear5_gravity_unknown gear5_bad.lmp "gravity fix nosuch does not exist"
                    -var args "gravity nosuch")
granwave_error_test(fix_gear5_gravity_not_gravity gear5_bad.lmp
                    "gravity fix g is a fix gear5, not a fix gravity" -var args "gravity g")
# a fix gravity that still applies its own force would count it twice
granwave_error_test(fix_gear5_gravity_not_disabled gear5_bad.lmp
                    "fix grav applies its force itself.*define it with the keyword disable"
                    -var args "gravity grav" -var grav "vector 0 -1 0")
# a second integrator of the same atoms (LAMMPS only warns); of others, fine
granwave_error_test(fix_gear5_integrated_twice gear5_bad.lmp
                    "Fix gear5 g: fix nve nve also integrates 1 of its atoms" -var other "fix nve all nve")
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
set_tests_properties(fix_gear5_gravity_used PROPERTIES FAIL_REGULAR_EXPRESSION "WARNING: Fix gear5|ERROR")
# restarts of earlier per-atom layouts: an error, not garbage
granwave_error_test(fix_gear5_old_layout_restart_2d gear5_old_restart.lmp
                    "restart record of 14 values is not the 2d layout" -var dim 2)
granwave_error_test(fix_gear5_old_layout_restart_3d gear5_old_restart.lmp
                    "restart record of 14 values is not the 3d layout" -var dim 3)
granwave_error_test(fix_gear5_layout2_restart_2d gear5_old_restart.lmp
                    "restart record of 12 values is not the 2d layout" -var layout 2 -var dim 2)
granwave_error_test(fix_gear5_layout2_restart_3d gear5_old_restart.lmp
                    "restart record of 15 values is not the 3d layout" -var layout 2 -var dim 3)
