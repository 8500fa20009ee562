# The paper pipeline (tools/paper) at its reduced `test` size: every scene
# runs, the report and its figures are written, and numbers that the physics
# fixes are checked (tests/checks/check_paper.py).
granwave_deck_check(paper_pipeline check_paper.py ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(paper_pipeline PROPERTIES TIMEOUT 300)
# The measures of Sec. IV on synthetic maps with planted answers (no LAMMPS run).
add_test(NAME drive_analysis COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_drive_analysis.py
         ${PROJECT_SOURCE_DIR}/tools)

# Every polydisperse construction of in.packing builds, settles and freezes
# the lattice's bonds, serial and np 2.
granwave_deck_check(packing_constructions check_packings.py ${PROJECT_SOURCE_DIR}/inputs)

# Bad construction options of inputs/in.packing: an ERROR line and exit 1.
# A number that is not one: LAMMPS of 2022 reads it as 0 in a formula, so the
# deck's check fails as an if; 4 Feb 2025 names the variable.
granwave_error_cases(packing_bad ../../inputs/in.packing
    "construction|construction must be sites, spaced or deposit, not lattice|construction=lattice"
    "spacing|spacing must be at least 1|construction=spaced|spacing=0.99"
    "fraction|needs whole NX >= 1 and NY >= 1 .* not NX 16.5|NX=16.5"
    "p_one|needs 0 <= P < 1 .* not P 1,|P=1"
    "not_a_number|Invalid Boolean syntax in if command\\|Variable P: Non-numeric|P=abc")
granwave_error_cases(equilibrate_bad ../../inputs/in.equilibrate
    "dt_zero|in.equilibrate needs dt > 0.*dt 0,|dt=0"
    "chunk_negative|in.equilibrate needs .*chunk -1,|chunk=-1")

# inputs/in.static: the settled packings' static equilibria (forces below
# 1e-13 N, at rest to 1e-24 J per bead), serial and np 2; bad input.
granwave_deck_check(static_equilibrium check_static.py ${PROJECT_SOURCE_DIR}/inputs)
granwave_error_cases(static_bad ../../inputs/in.static
    "engine|in.static needs -var engine granwave .pair hertz/lattice., not stock|engine=stock"
    "maxiter_negative|in.static needs ftol > 0 .N. and a whole maxiter >= 0.*maxiter -1|maxiter=-1"
    "jitter_negative|in.static needs jitter >= 0 .m. and a whole seed >= 1, not jitter -1|jitter=-1")

# in.pulse's front option; whether its front reached the far wall or it
# stopped at tmax (the .speed rows' passed flag, the depth fits without
# them); tools/regime.py (b against the amplitude over the static overlap)
# on planted sweeps (no LAMMPS run).
granwave_error_cases(pulse_bad ../../inputs/in.pulse
    "frontat|in.pulse frontat must be 0 .* not 1.5|frontat=1.5"
    "no_step|in.pulse needs A > 0 .*: A 0,|A=0"
    "step_not_a_number|Invalid Boolean syntax in if command\\|Variable A: Non-numeric|A=abc"
    "arrive_zero|in.pulse needs .*0 < arrive <= 1.*arrive 0,|arrive=0"
    "network|in.pulse network must be yes or no, not maybe|network=maybe")
granwave_error_cases(drive_deck_bad ../../inputs/in.drive
    "freq_zero|in.drive needs freq > 0 .*freq 0,|freq=0"
    "freq_not_a_number|Invalid Boolean syntax in if command\\|Variable freq: Non-numeric|freq=abc"
    "nchunk_fraction|in.drive needs .*whole nchunk >= 1.*nchunk 2.5,|nchunk=2.5")
granwave_deck_check(pulse_arrival check_pulse_arrival.py ${PROJECT_SOURCE_DIR}/inputs
                    ${PROJECT_SOURCE_DIR}/tools)
add_test(NAME regime_tool COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_regime_tool.py
         ${PROJECT_SOURCE_DIR}/tools)

# tools/gaps.py finds a planted slip line (no LAMMPS run).
add_test(NAME gaps_analysis COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_gaps.py
         ${PROJECT_SOURCE_DIR}/tools)

# in.drive's own checks of its variables: one ERROR line each
granwave_error_cases(drive_error drive_bad.lmp
    "window_too_long|window = 99 cycles of a 2-cycle drive. use -var window 1 or less|window=99"
    "window_zero|window = 0 cycles of a 2-cycle drive|window=0"
    "resume|resume must be no .* or yes .*, not maybe|window=1|resume=maybe"
    "dispevery|samples every 7 steps, but its windows end at steps 20000, 20000 and 40000|window=1|dispevery=7"
    "resume_dt|in.drive: the drive restart drive_bad.pack was made at dt .* s, not 5e-7 s. resume it with -var dt|window=1|resume=yes")
# inputs/in.linear against the response of the state its drive starts from
# (not of the driven state at its last step), serial and np 2.
granwave_deck_check(linear_deck check_linear_deck.py ${PROJECT_SOURCE_DIR}/inputs)
# in.linear's own checks of its variables (before it reads its restart file)
granwave_error_cases(linear_bad ../../inputs/in.linear
    "window_zero|in.linear needs a whole window >= 1 cycle.*window 0,|window=0"
    "window_fraction|in.linear needs a whole window >= 1 cycle.*window 1.5,|window=1.5"
    "accel_zero|in.linear needs .*accel != 0.*accel 0,|accel=0"
    "freq_negative|in.linear needs .*freq > 0.*freq -100,|freq=-100")
# tools/linear_compare.py (drive against linear response) on planted maps.
add_test(NAME linear_compare_tool COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_linear_compare.py
         ${PROJECT_SOURCE_DIR}/tools)
# tools/modes.py (a drive's field projected on the modes) on planted modes.
add_test(NAME modes_tool COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_modes_tool.py
         ${PROJECT_SOURCE_DIR}/tools)
# The commands of tools/ on missing, wrong or out-of-range input: an ERROR
# line or a usage error naming it, never a traceback (no LAMMPS run).
add_test(NAME tools_bad_input COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_tools_bad_input.py
         ${PROJECT_SOURCE_DIR}/tools)

# the tools' parameters come from the decks (in.params, in.packing, in.drive).
add_test(NAME tools_params_from_decks COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_params.py
         ${PROJECT_SOURCE_DIR}/tools ${PROJECT_SOURCE_DIR}/inputs)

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

# every command of tools/ and bench/ answers --help (exit 0, a description)
add_test(NAME commands_help COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_help.py
         ${PROJECT_SOURCE_DIR})

# tools/scan (granwave.scan): planted responses (a localised one found, a
# smooth one not), inputs/in.response against another deck's compute
# linear/response of the same state, serial and np 2, the undamped phases,
# the tool's table and its reuse of made maps; in.response's bad input.
granwave_deck_check(scan check_scan.py ${PROJECT_SOURCE_DIR}/inputs)
granwave_error_cases(response_bad ../../inputs/in.response
    "freq_zero|in.response needs freq > 0 .*not freq 0,|freq=0"
    "dscale_negative|in.response needs .*dscale >= 0.*, not .*dscale -1|dscale=-1"
    "nmodes_fraction|in.response needs .*a whole nmodes >= 0, not .*nmodes 2.5|nmodes=2.5"
    "freq_not_a_number|Invalid Boolean syntax in if command\\|Variable freq: Non-numeric|freq=abc"
    "engine|in.response needs -var engine granwave .pair hertz/lattice., not stock|engine=stock")
