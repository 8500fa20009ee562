# The three core styles together on a scene from inputs/: restart and MPI.
granwave_deck_check(engine_restart_and_mpi check_engine.py ${PROJECT_SOURCE_DIR}/inputs)
