# compute wave/front: rows and tie-break in LAMMPS, serial and np 2; the
# front of a pulse and fix front/speed's fit against direct tracking;
# tools/front.py (the dump-based front of a pulse) on a planted front that
# starts at step 5000, with the time step from the log; bad input.
granwave_lammps_test(test_compute_wave_front)
granwave_lammps_test_np2(test_compute_wave_front)
granwave_deck_check(diagnostics_front check_diagnostics.py front ${PROJECT_SOURCE_DIR}/inputs)
add_test(NAME front_tool COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_front_tool.py
         ${PROJECT_SOURCE_DIR}/tools)
# bad input: one clear ERROR per case (tests/decks/diagnostics_bad.lmp)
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
    "front_not_peratom|compute front does not compute a per-atom vector|cmd=compute f all wave/front c_front")
