# Stability limits behind the time-step advisor, energy ledger and guards.
granwave_kernel_test(test_stability_kernel test_stability_kernel.cpp)
