# Stability limits behind the time-step advisor, energy ledger and guards.
granwave_kernel_test(test_stability_kernel test_stability_kernel.cpp)

# fix energy/ledger: balance residual, step work, restart, MPI
add_test(NAME fix_energy_ledger
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_energy_ledger.py ${PROJECT_SOURCE_DIR}/inputs)
set_tests_properties(fix_energy_ledger PROPERTIES PROCESSORS 2
  ENVIRONMENT "GRANWAVE_LMP=$<TARGET_FILE:lmp_granwave>;GRANWAVE_MPIRUN=${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe")
