# Restart state and redefinitions: the arguments that head a fix's restart
# record (restart_args.h), and each style's ERROR when a fix is defined again
# on a restart with another argument (tests/decks/restart_mismatch.lmp).
granwave_kernel_test(test_restart_args test_restart_args.cpp)
granwave_error_cases(restart_mismatch_drive restart_mismatch.lmp drive2
    "group|all wall/drive x sine 1e-7 100 start 1e-5|wall/drive drive: group: restart file left, this command all"
    "dimension|left wall/drive y sine 1e-7 100 start 1e-5|dimension: restart file x, this command y"
    "shape|left wall/drive x step 1e-7 start 1e-5|shape: restart file sine, this command step"
    "amplitude|left wall/drive x sine 2e-7 100 start 1e-5|amplitude: restart file 1e-07, this command 2e-07"
    "frequency|left wall/drive x sine 1e-7 200 start 1e-5|frequency: restart file 100, this command 200"
    "start|left wall/drive x sine 1e-7 100|start: restart file 1e-05, this command 0")
granwave_error_cases(restart_mismatch_lockin restart_mismatch.lmp lock2
    "group|left lockin 100 start 1e-5 accel f_integ|lockin lock: group: restart file all, this command left"
    "frequency|all lockin 200 start 1e-5 accel f_integ|frequency: restart file 100, this command 200"
    "start|all lockin 100 accel f_integ|start: restart file 1e-05, this command 0"
    "accel|all lockin 100 start 1e-5|accel: restart file another ID, this command [(]none[)]")
granwave_error_cases(restart_mismatch_front_speed restart_mismatch.lmp speed2
    "xwindow|all front/speed 5 c_front xwindow 1e-3 6e-3|front/speed speed: xwindow XHI: restart file 0.005, this command 0.006"
    "no_xwindow|all front/speed 5 c_front|xwindow XLO: restart file 0.001"
    "compute|all front/speed 5 c_front2 xwindow 1e-3 5e-3|front compute: restart file another ID, this command c_front2")
# the same definitions continue; front/speed's N only thins the samples
set(rundir ${CMAKE_CURRENT_BINARY_DIR}/runs/restart_same_definition)
file(MAKE_DIRECTORY ${rundir})
add_test(NAME restart_same_definition
         COMMAND ${GRANWAVE_LMP} -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/restart_mismatch.lmp -log none
                 -var inputs ${PROJECT_SOURCE_DIR}/inputs
                 -var speed2 "all front/speed 7 c_front xwindow 1e-3 5e-3")
set_tests_properties(restart_same_definition PROPERTIES WORKING_DIRECTORY ${rundir}
                     PASS_REGULAR_EXPRESSION "continued: step 30" FAIL_REGULAR_EXPRESSION "ERROR")
