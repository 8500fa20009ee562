# fix front/speed: its line fit is tested in test_lsq_kernel
# (fix_lockin.cmake), its speed against direct tracking of a pulse in
# diagnostics_front (compute_wave_front.cmake); here its bad input.
# bad input: one clear ERROR per case (tests/decks/diagnostics_bad.lmp)
granwave_error_cases(diagnostics_error diagnostics_bad.lmp
    "speed_args|expected N c_ID|cmd=fix s all front/speed 10"
    "speed_every|N must be > 0|cmd=fix s all front/speed 0 c_front"
    "speed_not_c|front is not c_ID|cmd=fix s all front/speed 10 front"
    "speed_no_compute|compute nope does not exist|cmd=fix s all front/speed 10 c_nope"
    "speed_not_front|compute pe is not compute wave/front|cmd=fix s all front/speed 10 c_pe"
    "speed_window|xwindow needs XLO XHI|cmd=fix s all front/speed 10 c_front xwindow 1"
    "speed_window_order|XLO must be < XHI|cmd=fix s all front/speed 10 c_front xwindow 2 1"
    "speed_keyword|unknown keyword twindow|cmd=fix s all front/speed 10 c_front twindow 0 1")
