# Extreme cases: Y = 1e12 Pa, zero gravity, open gaps, single row / column,
# one atom, empty groups (physics checked) ...
granwave_deck_check(extreme_cases check_extreme.py ${PROJECT_SOURCE_DIR}/inputs)
# ... and the ones that must stop with a clear ERROR
granwave_error_cases(extreme extreme.lmp
    "atoms_leaving_box|Lost atoms: original 2 current|case=lost"
    "nonfinite_velocity|non-finite position or velocity of atom 2 at step 0|case=nonfinite")
