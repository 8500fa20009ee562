# fix energy/ledger: balance residual, step work, restart, MPI
granwave_deck_check(fix_energy_ledger check_energy_ledger.py ${PROJECT_SOURCE_DIR}/inputs)
