# In-situ diagnostics: compute wave/front, fix front/speed, fix lockin,
# compute contact/local. Kernels, in-process physics (serial and np2),
# launcher scene checks (front vs direct tracking, contacts of the
# equilibrated packing, lock-in restart), bad input.
granwave_kernel_test(test_lsq_kernel test_lsq_kernel.cpp)

granwave_lammps_test(test_diagnostics test_diagnostics.cpp)
granwave_lammps_test_np2(test_diagnostics)

foreach(mode front contacts lockin)
  add_test(NAME diagnostics_${mode}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_diagnostics.py ${mode}
                   ${PROJECT_SOURCE_DIR}/inputs)
  set_tests_properties(diagnostics_${mode} PROPERTIES PROCESSORS 2
    ENVIRONMENT "GRANWAVE_LMP=${GRANWAVE_LMP};GRANWAVE_MPIRUN=${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe")
endforeach()
