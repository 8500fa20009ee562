# In-situ diagnostics: compute wave/front, fix front/speed, fix lockin,
# compute contact/local. Kernels, in-process physics (serial and np2),
# launcher scene checks (front vs direct tracking, contacts of the
# equilibrated packing, lock-in restart), bad input.
granwave_kernel_test(test_lsq_kernel)

granwave_lammps_test(test_diagnostics)
granwave_lammps_test_np2(test_diagnostics)

foreach(mode front contacts lockin)
  granwave_deck_check(diagnostics_${mode} check_diagnostics.py ${mode} ${PROJECT_SOURCE_DIR}/inputs)
endforeach()

# bad input: one clear ERROR per case
granwave_error_cases(diagnostics_error diagnostics_bad.lmp
    "front_no_pe|expected c_ID of a per-atom energy|cmd=compute f all wave/front"
    "front_not_c|pe is not c_ID|cmd=compute f all wave/front pe"
    "front_diameter|diameter must be > 0|cmd=compute f all wave/front c_pe diameter -1"
    "front_static|static maybe: must be yes or no|cmd=compute f all wave/front c_pe static maybe"
    "front_keyword|unknown keyword depth|cmd=compute f all wave/front c_pe depth 1"
    "front_keyword_last|unknown keyword foo|cmd=compute f all wave/front c_pe foo"
    "front_missing|missing value for diameter|cmd=compute f all wave/front c_pe diameter"
    "front_empty|group nobody is empty|cmd=compute f nobody wave/front c_pe"
    "front_no_compute|compute nope does not exist|cmd=compute f all wave/front c_nope"
    "front_not_peratom|compute front does not compute a per-atom vector|cmd=compute f all wave/front c_front"
    "speed_args|expected N c_ID|cmd=fix s all front/speed 10"
    "speed_every|N must be > 0|cmd=fix s all front/speed 0 c_front"
    "speed_not_c|front is not c_ID|cmd=fix s all front/speed 10 front"
    "speed_no_compute|compute nope does not exist|cmd=fix s all front/speed 10 c_nope"
    "speed_not_front|compute pe is not compute wave/front|cmd=fix s all front/speed 10 c_pe"
    "speed_window|xwindow needs XLO XHI|cmd=fix s all front/speed 10 c_front xwindow 1"
    "speed_window_order|XLO must be < XHI|cmd=fix s all front/speed 10 c_front xwindow 2 1"
    "speed_keyword|unknown keyword twindow|cmd=fix s all front/speed 10 c_front twindow 0 1"
    "lockin_args|expected FREQ|cmd=fix l all lockin"
    "lockin_freq|FREQ must be > 0|cmd=fix l all lockin -5"
    "lockin_number|Expected floating point|cmd=fix l all lockin abc"
    "lockin_start|start must be >= 0|cmd=fix l all lockin 100 start -1"
    "lockin_missing|missing value for start|cmd=fix l all lockin 100 start"
    "lockin_accel|accel v_a: must be f_ID|cmd=fix l all lockin 100 accel v_a"
    "lockin_no_fix|fix nope does not exist|cmd=fix l all lockin 100 accel f_nope"
    "lockin_no_array|fix nve has no per-atom array|cmd=fix l all lockin 100 accel f_nve"
    "lockin_signal|signal v_a: must be c_ID or f_ID|cmd=fix l all lockin 100 signal v_a"
    "lockin_twice|accel, signal or displace given twice|cmd=fix l all lockin 100 accel f_nve signal c_pe"
    "lockin_displace_twice|accel, signal or displace given twice|cmd=fix l all lockin 100 displace c_pe signal c_pe"
    "lockin_displace|displace v_a: must be c_ID or f_ID|cmd=fix l all lockin 100 displace v_a"
    "lockin_no_compute|compute nope does not exist|cmd=fix l all lockin 100 signal c_nope"
    "lockin_scalar_compute|compute thermo_pe has no per-atom array|cmd=fix l all lockin 100 signal c_thermo_pe"
    "lockin_period|shorter than three samples .*every 1 timesteps|cmd=fix l all lockin 2e4"
    "lockin_two_samples|shorter than three samples .*every 1 timesteps|cmd=fix l all lockin 16666.6666667"
    "lockin_keyword_last|unknown keyword foo|cmd=fix l all lockin 100 foo"
    "lockin_every|every 0: must be >= 1|cmd=fix l all lockin 100 every 0"
    "lockin_every_slow|shorter than three samples .*every 200 timesteps.*sample more often|cmd=fix l all lockin 100 every 200"
    "lockin_keyword|unknown keyword phase|cmd=fix l all lockin 100 phase 1"
    "contact_args|no arguments expected|cmd=compute c all contact/local 1"
    "lockin_driven|3 of its atoms are driven by fix wall/drive d, and f/m is not their acceleration|pre=fix d three wall/drive x step 1e-7|cmd=fix l all lockin 100"
    "contact_pair|requires pair_style hertz/lattice|cmd=compute c all contact/local|pairstyle=granular|paircoeff=* * hertz 1e8 0 tangential linear_nohistory 0 0")

# tools/front.py (the dump-based front of a pulse) on a planted front that
# starts at step 5000, with the time step from the log
add_test(NAME front_tool COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_front_tool.py
         ${PROJECT_SOURCE_DIR}/tools)

# compute linear/response: the small-amplitude limit of the time-domain
# drive (and not the strong one), serial = np 2; bad input.
granwave_deck_check(linear_response check_linear_response.py)
granwave_error_cases(linear_response linear_response.lmp
    "step_drive|fix drive is a step. the response is to a sine drive|drive=step"
    "nothing_free|Compute linear/response: no atom component is free|heldy=all|heldx=all")

# compute linear/modes: its kernel against dense eigen-solves at every kind
# of target; a chain's analytic spectrum, serial and np 2; bad input.
granwave_kernel_test(test_lattice_modes)
granwave_deck_check(linear_modes check_linear_modes.py)
# 1e400: the compute's own check, or LAMMPS's range check (4 Feb 2025)
granwave_error_cases(linear_modes linear_modes.lmp
    "negative_freq|FREQ -5 must be a finite frequency >= 0|freq=-5"
    "infinite_freq|FREQ 1e400 must be a finite frequency >= 0\\|number 1e400 .* out of range|freq=1e400"
    "too_few_free|fewer than N [+] 1 = 5 free components. use a smaller N|NX=3"
    "huge_n|fewer than N [+] 1 = 100001 components .40 atoms, 2 each.. use a smaller N|nmodes=100000")

# both linear computes in 3d: an ERROR at their first output (the gather).
granwave_error_cases(linear_3d linear_3d.lmp
    "modes|Compute linear/modes supports 2d only|compute=linear/modes 2 0"
    "response|Compute linear/response supports 2d only|compute=linear/response drive")

# inputs/in.modes as shipped on settled packings: its dumps' columns,
# M-orthonormal shapes, held components at rest, np 2 = serial.
granwave_deck_check(modes_deck check_modes_deck.py ${PROJECT_SOURCE_DIR}/inputs
                    ${PROJECT_SOURCE_DIR}/tools)

# inputs/in.dispersion + tools/dispersion.py: the periodic triangular
# lattice's branches against the analytic ones, serial and np 2, and a
# gravity packing's against its bands' stiffnesses; bad input.
granwave_deck_check(dispersion check_dispersion.py ${PROJECT_SOURCE_DIR}/inputs
                    ${PROJECT_SOURCE_DIR}/tools)
granwave_error_cases(dispersion_bad ../../inputs/in.dispersion
    "nx|NX a multiple of 3 .* not NX = 25, NY = 24|NX=25"
    "ny|NY even .* not NX = 24, NY = 5|NY=5"
    "overlap|needs 0 < overlap < D = 1.0e-3, not 0|overlap=0"
    "scene|scene must be lattice or packing, not box|scene=box"
    "seed_zero|in.dispersion needs whole seed >= 1.*not seed 0,|seed=0")
# tools/dispersion.py --bonds (a packing between walls, bands of rows) on
# planted waves (no LAMMPS run).
add_test(NAME dispersion_packing_tool COMMAND ${PYTHON3}
         ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_dispersion_packing.py ${PROJECT_SOURCE_DIR}/tools)
