# compute contact/local: the bonds of a compressed lattice in LAMMPS,
# serial and np 2; the contacts of the equilibrated packings; bad input.
granwave_lammps_test(test_compute_contact_local)
granwave_lammps_test_np2(test_compute_contact_local)
granwave_deck_check(diagnostics_contacts check_diagnostics.py contacts ${PROJECT_SOURCE_DIR}/inputs)
# bad input: one clear ERROR per case (tests/decks/diagnostics_bad.lmp)
granwave_error_cases(diagnostics_error diagnostics_bad.lmp
    "contact_args|no arguments expected|cmd=compute c all contact/local 1"
    "contact_pair|requires pair_style hertz/lattice|cmd=compute c all contact/local|pairstyle=granular|paircoeff=* * hertz 1e8 0 tangential linear_nohistory 0 0")
