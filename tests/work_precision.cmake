# bench/work-precision --quick: observed orders of convergence of every
# integrator on the reference problems (never timings).
add_test(NAME work_precision
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_work_precision.py
                 ${PROJECT_SOURCE_DIR}/bench/work-precision)
set_tests_properties(work_precision PROPERTIES TIMEOUT 600
  ENVIRONMENT "GRANWAVE_LMP=$<TARGET_FILE:lmp_granwave>")
