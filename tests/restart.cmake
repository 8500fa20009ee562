# Restart state and redefinitions: the arguments that head a fix's restart
# record (restart_args.h), and each style's ERROR when a fix is defined again
# on a restart with another argument (tests/decks/restart_mismatch.lmp).
granwave_kernel_test(test_restart_args)
granwave_error_cases(restart_mismatch restart_mismatch.lmp
    "drive_group|wall/drive drive: group: restart file left, this command all|drive2=all wall/drive x sine 1e-7 100 start 1e-5"
    "drive_dimension|dimension: restart file x, this command y|drive2=left wall/drive y sine 1e-7 100 start 1e-5"
    "drive_shape|shape: restart file sine, this command step|drive2=left wall/drive x step 1e-7 start 1e-5"
    "drive_amplitude|amplitude: restart file 1e-07, this command 2e-07|drive2=left wall/drive x sine 2e-7 100 start 1e-5"
    "drive_frequency|frequency: restart file 100, this command 200|drive2=left wall/drive x sine 1e-7 200 start 1e-5"
    "drive_start|start: restart file 1e-05, this command 0|drive2=left wall/drive x sine 1e-7 100"
    "lockin_group|lockin lock: group: restart file all, this command left|lock2=left lockin 100 start 1e-5 accel f_integ"
    "lockin_frequency|frequency: restart file 100, this command 200|lock2=all lockin 200 start 1e-5 accel f_integ"
    "lockin_start|start: restart file 1e-05, this command 0|lock2=all lockin 100 accel f_integ"
    "lockin_accel|signal: restart file another ID, this command [(]none[)]|lock2=all lockin 100 start 1e-5"
    "front_speed_xwindow|front/speed speed: xwindow XHI: restart file 0.005, this command 0.006|speed2=all front/speed 5 c_front xwindow 1e-3 6e-3"
    "front_speed_no_xwindow|xwindow XLO: restart file 0.001|speed2=all front/speed 5 c_front"
    "front_speed_compute|front compute: restart file another ID, this command c_front2|speed2=all front/speed 5 c_front2 xwindow 1e-3 5e-3")
# the same definitions continue; front/speed's N only thins the samples
set(rundir ${CMAKE_CURRENT_BINARY_DIR}/runs/restart_same_definition)
file(MAKE_DIRECTORY ${rundir})
add_test(NAME restart_same_definition
         COMMAND ${GRANWAVE_LMP} -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/restart_mismatch.lmp -log none
                 -var inputs ${PROJECT_SOURCE_DIR}/inputs
                 -var speed2 "all front/speed 7 c_front xwindow 1e-3 5e-3")
set_tests_properties(restart_same_definition PROPERTIES WORKING_DIRECTORY ${rundir}
                     PASS_REGULAR_EXPRESSION "continued: step 30" FAIL_REGULAR_EXPRESSION "ERROR")
