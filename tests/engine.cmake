# The three core styles together on a scene from inputs/: restart and MPI.
add_test(NAME engine_restart_and_mpi
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_engine.py ${PROJECT_SOURCE_DIR}/inputs)
set_tests_properties(engine_restart_and_mpi PROPERTIES PROCESSORS 2
  ENVIRONMENT "GRANWAVE_LMP=$<TARGET_FILE:lmp_granwave>;GRANWAVE_MPIRUN=${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe")
