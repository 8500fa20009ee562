# In-situ diagnostics: compute wave/front, fix front/speed, fix lockin,
# compute contact/local. Kernels, in-process physics (serial and np2),
# launcher scene checks (front vs direct tracking, contacts of the
# equilibrated packing, lock-in restart), bad input.
granwave_kernel_test(test_lsq_kernel test_lsq_kernel.cpp)

granwave_lammps_test(test_diagnostics test_diagnostics.cpp)
granwave_lammps_test_np2(test_diagnostics)

foreach(mode front contacts lockin)
  granwave_deck_check(diagnostics_${mode} check_diagnostics.py ${mode} ${PROJECT_SOURCE_DIR}/inputs)
endforeach()

# bad input: one clear ERROR per case
granwave_error_cases(diagnostics_error diagnostics_bad.lmp cmd
    "front_no_pe|compute f all wave/front|expected c_ID of a per-atom energy"
    "front_not_c|compute f all wave/front pe|pe is not c_ID"
    "front_diameter|compute f all wave/front c_pe diameter -1|diameter must be > 0"
    "front_static|compute f all wave/front c_pe static maybe|static maybe: must be yes or no"
    "front_keyword|compute f all wave/front c_pe depth 1|unknown keyword depth"
    "front_missing|compute f all wave/front c_pe diameter|missing value for diameter"
    "front_empty|compute f nobody wave/front c_pe|group nobody is empty"
    "front_no_compute|compute f all wave/front c_nope|compute nope does not exist"
    "front_not_peratom|compute f all wave/front c_front|compute front does not compute a per-atom vector"
    "speed_args|fix s all front/speed 10|expected N c_ID"
    "speed_every|fix s all front/speed 0 c_front|N must be > 0"
    "speed_not_c|fix s all front/speed 10 front|front is not c_ID"
    "speed_no_compute|fix s all front/speed 10 c_nope|compute nope does not exist"
    "speed_not_front|fix s all front/speed 10 c_pe|compute pe is not compute wave/front"
    "speed_window|fix s all front/speed 10 c_front xwindow 1|xwindow needs XLO XHI"
    "speed_window_order|fix s all front/speed 10 c_front xwindow 2 1|XLO must be < XHI"
    "speed_keyword|fix s all front/speed 10 c_front twindow 0 1|unknown keyword twindow"
    "lockin_args|fix l all lockin|expected FREQ"
    "lockin_freq|fix l all lockin -5|FREQ must be > 0"
    "lockin_number|fix l all lockin abc|Expected floating point"
    "lockin_start|fix l all lockin 100 start -1|start must be >= 0"
    "lockin_missing|fix l all lockin 100 start|missing value for start"
    "lockin_accel|fix l all lockin 100 accel v_a|accel v_a: must be f_ID"
    "lockin_no_fix|fix l all lockin 100 accel f_nope|fix nope does not exist"
    "lockin_no_array|fix l all lockin 100 accel f_nve|fix nve has no per-atom array"
    "lockin_period|fix l all lockin 2e4|shorter than two timesteps"
    "lockin_keyword|fix l all lockin 100 phase 1|unknown keyword phase"
    "contact_args|compute c all contact/local 1|no arguments expected")
granwave_error_test(diagnostics_error_lockin_driven diagnostics_bad.lmp
                    "3 of its atoms are driven by fix wall/drive d, and f/m is not their acceleration"
                    -var pre "fix d three wall/drive x step 1e-7" -var cmd "fix l all lockin 100")
granwave_error_test(diagnostics_error_contact_pair diagnostics_bad.lmp
                    "requires pair_style hertz/lattice" -var cmd "compute c all contact/local"
                    -var pairstyle "granular"
                    -var paircoeff "* * hertz 1e8 0 tangential linear_nohistory 0 0")

# tools/front.py (the dump-based front of a pulse) on a planted front that
# starts at step 5000, with the time step from the log
add_test(NAME front_tool COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_front_tool.py
         ${PROJECT_SOURCE_DIR}/tools)
