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

granwave_error_cases(linear_3d linear_3d.lmp
    "modes|Compute linear/modes supports 2d only|compute=linear/modes 2 0")

# inputs/in.modes as shipped on settled packings: its dumps' columns,
# M-orthonormal shapes, held components at rest, np 2 = serial.
granwave_deck_check(modes_deck check_modes_deck.py ${PROJECT_SOURCE_DIR}/inputs
                    ${PROJECT_SOURCE_DIR}/tools)
