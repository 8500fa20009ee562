# lmp_granwave accepts lmp's flags and reproduces the lmp of its LAMMPS on a
# stock deck.
if(GRANWAVE_LAMMPS_LMP)
  add_test(NAME launcher_matches_lmp
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_launcher.py ${GRANWAVE_LMP}
                   ${GRANWAVE_LAMMPS_LMP} ${CMAKE_CURRENT_SOURCE_DIR}/decks/stock_lj.lmp)
  add_test(NAME launcher_matches_lmp_np2
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_launcher.py ${GRANWAVE_LMP}
                   ${GRANWAVE_LAMMPS_LMP} ${CMAKE_CURRENT_SOURCE_DIR}/decks/stock_lj.lmp
                   ${GRANWAVE_MPIRUN} -np 2)
  set_tests_properties(launcher_matches_lmp_np2 PROPERTIES PROCESSORS 2)
endif()

# Upstream's loader: the lmp of this LAMMPS, if it has the PLUGIN package,
# loads granwaveplugin.so and gives every style's outputs bitwise as
# lmp_granwave does (bench/trajectories: mono and poly, serial and np 2,
# AVX2 and SSE2); the error tables run through it too (granwave_error_cases).
if(GRANWAVE_UPSTREAM_LMP)
  add_test(NAME upstream_loader_bitwise
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_upstream_loader.py
                   ${PROJECT_SOURCE_DIR}/bench/trajectories ${GRANWAVE_LMP}
                   ${GRANWAVE_UPSTREAM_LMP} $<TARGET_FILE:granwaveplugin>)
  set_tests_properties(upstream_loader_bitwise PROPERTIES PROCESSORS 2)
endif()
granwave_error_cases(launcher_plugin plugin_bad.lmp
    "unknown_subcommand|unknown sub-command reload|cmd=reload"
    "load_no_file|plugin load command: missing file name|cmd=load"
    "unload_args|plugin unload command: expected STYLE NAME|cmd=unload pair")
granwave_deck_check(plugin_load_provides_styles check_plugin.py $<TARGET_FILE:granwaveplugin> ${PROJECT_SOURCE_DIR}/inputs)
granwave_deck_check(launcher_styles_survive_clear check_clear.py ${PROJECT_SOURCE_DIR}/inputs)
# a clear inside an included file is out of the launcher's reach: an ERROR
# that names it, before the include runs (not "Unrecognized pair style")
granwave_error_cases(launcher clear_in_include.lmp
    "clear_in_include|clear_then_scene.lmp: the clear in line 2 removes granwave's styles, which line 3 uses.*move the clear there")
add_test(NAME launcher_clear_in_include_np2
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checks/expect_error.sh "clear_then_scene.lmp: the clear in line 2"
                 ${GRANWAVE_MPIRUN} -np 2 ${GRANWAVE_LMP}
                 -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/clear_in_include.lmp -log none
                 -var decks ${CMAKE_CURRENT_SOURCE_DIR}/decks -var inputs ${PROJECT_SOURCE_DIR}/inputs)
set_tests_properties(launcher_clear_in_include_np2 PROPERTIES PROCESSORS 2
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/runs/launcher_clear_in_include)

# The Python front door (python/granwave, examples/python/drive_lockin.py),
# where python3 has a lammps module of the LAMMPS granwave is built with.
execute_process(COMMAND ${PYTHON3} -c
                "import lammps; print(lammps.lammps(cmdargs=['-log','none','-screen','none']).version())"
                OUTPUT_VARIABLE _python_lammps OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(_python_lammps STREQUAL GRANWAVE_LAMMPS_VERSION)
  add_test(NAME python_front_door
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_python.py
                   ${PROJECT_SOURCE_DIR}/examples/python/drive_lockin.py
                   ${PROJECT_SOURCE_DIR}/python $<TARGET_FILE:granwaveplugin>)
else()
  message(STATUS "granwave tests: no python3 lammps module of LAMMPS ${GRANWAVE_LAMMPS_VERSION} "
          "(found '${_python_lammps}'): python_front_door not run")
endif()

# examples/: every deck runs as it is and gives its log excerpt, serial and np 2.
granwave_deck_check(examples_as_shipped check_examples.py ${GRANWAVE_LMP} ${PROJECT_SOURCE_DIR}/examples)

# tools/build-lammps takes its deb-src mirror from apt's configuration.
add_test(NAME build_lammps_mirror
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checks/check_build_lammps_mirror.sh
                 ${PROJECT_SOURCE_DIR}/tools)
