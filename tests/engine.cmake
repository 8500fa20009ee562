# The three core styles together on a scene from inputs/: restart and MPI.
granwave_deck_check(engine_restart_and_mpi check_engine.py ${PROJECT_SOURCE_DIR}/inputs)

# The AVX2 loops give the bits of the SSE2 loops, serial and np 2.
granwave_deck_check(simd_paths_bitwise check_simd_paths.py ${PROJECT_SOURCE_DIR}/inputs)

# The AVX2 units define only their entry points and double4 code.
if(TARGET granwave_avx2)
  add_test(NAME avx2_objects_self_contained
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_avx2_objects.sh
                   $<TARGET_OBJECTS:granwave_avx2>
           COMMAND_EXPAND_LISTS)
endif()
