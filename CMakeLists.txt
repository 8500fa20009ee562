cmake_minimum_required(VERSION 3.16)
project(granwave LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
# Debian 12's LAMMPS by default; another installed LAMMPS with
# -D LAMMPS_DIR=<prefix>/lib/cmake/LAMMPS (tools/build-lammps makes one)
find_package(LAMMPS REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

# What differs between the LAMMPS generations granwave supports is detected
# here, from the installed LAMMPS, and nowhere else:
#  - its version (find_package), for the plugin's version string and for
#    the tests and decks whose syntax changed (GRANWAVE_LAMMPS_VERSION);
#  - whether it installs its own fmt (4 Feb 2025 does). Debian 12's liblammps (29
#    Sep 2021) compiles a private fmt v7 in but ships no fmt headers, and
#    its headers call fmt::make_args_checked, which fmt 9 no longer has:
#    lammps_fmt_compat.h (force-included) and .cpp adapt them to the system
#    fmt. A LAMMPS with its own fmt needs neither, and exports the
#    formatting entry points itself;
#  - whether errors are exceptions (exceptions.h installed, as with 4 Feb
#    2025 or a LAMMPS_EXCEPTIONS build): lmp_granwave then catches them as
#    upstream's main does;
#  - whether it installs command.h (Debian 12 does not: lammps_command.h
#    declares the same class then);
#  - how an abort exception gives its communicator (get_universe()).
unset(GRANWAVE_LAMMPS_FMT CACHE)
unset(GRANWAVE_LAMMPS_EXCEPTIONS_H CACHE)
unset(GRANWAVE_LAMMPS_COMMAND_H CACHE)
get_target_property(GRANWAVE_LAMMPS_INCLUDES LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
find_file(GRANWAVE_LAMMPS_FMT fmt/format.h PATHS ${GRANWAVE_LAMMPS_INCLUDES} NO_DEFAULT_PATH)
find_file(GRANWAVE_LAMMPS_EXCEPTIONS_H exceptions.h PATHS ${GRANWAVE_LAMMPS_INCLUDES}
          NO_DEFAULT_PATH)
set(GRANWAVE_LAMMPS_VERSION ${LAMMPS_VERSION})
# LAMMPS's own version string, "29 Sep 2021": what its plugin loader compares
string(SUBSTRING ${LAMMPS_VERSION} 0 4 _year)
string(SUBSTRING ${LAMMPS_VERSION} 4 2 _month)
string(SUBSTRING ${LAMMPS_VERSION} 6 2 _day)
math(EXPR _day "${_day}")
math(EXPR _month "${_month} - 1")
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(GET _months ${_month} _month)
set(GRANWAVE_LAMMPS_VERSION_STRING "${_day} ${_month} ${_year}")
set(GRANWAVE_LAMMPS_DEFINITIONS GRANWAVE_LAMMPS_VERSION=${GRANWAVE_LAMMPS_VERSION}
    "GRANWAVE_LAMMPS_VERSION_STRING=\"${GRANWAVE_LAMMPS_VERSION_STRING}\"")
if(GRANWAVE_LAMMPS_EXCEPTIONS_H)
  list(APPEND GRANWAVE_LAMMPS_DEFINITIONS GRANWAVE_LAMMPS_EXCEPTIONS)
  # the communicator of an abort: get_universe() (4 Feb 2025) or the public
  # member universe (29 Sep 2021)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_INCLUDES ${GRANWAVE_LAMMPS_INCLUDES})
  set(CMAKE_REQUIRED_LIBRARIES MPI::MPI_CXX)
  unset(GRANWAVE_LAMMPS_GET_UNIVERSE CACHE)
  check_cxx_source_compiles("#include \"exceptions.h\"
int main() { LAMMPS_NS::LAMMPSAbortException e(\"\", MPI_COMM_WORLD); return e.get_universe() == MPI_COMM_WORLD; }"
                            GRANWAVE_LAMMPS_GET_UNIVERSE)
  if(GRANWAVE_LAMMPS_GET_UNIVERSE)
    list(APPEND GRANWAVE_LAMMPS_DEFINITIONS GRANWAVE_LAMMPS_GET_UNIVERSE)
  endif()
endif()
find_file(GRANWAVE_LAMMPS_COMMAND_H command.h PATHS ${GRANWAVE_LAMMPS_INCLUDES} NO_DEFAULT_PATH)
if(GRANWAVE_LAMMPS_COMMAND_H)
  list(APPEND GRANWAVE_LAMMPS_DEFINITIONS GRANWAVE_LAMMPS_COMMAND_H)
endif()
if(NOT GRANWAVE_LAMMPS_FMT)
  find_package(fmt REQUIRED)
endif()
foreach(_feature FMT EXCEPTIONS_H COMMAND_H)
  if(GRANWAVE_LAMMPS_${_feature})
    set(_has_${_feature} yes)
  else()
    set(_has_${_feature} no)
  endif()
endforeach()
message(STATUS "granwave: LAMMPS ${GRANWAVE_LAMMPS_VERSION_STRING} (${LAMMPS_DIR}): own fmt "
        "${_has_FMT}, exceptions ${_has_EXCEPTIONS_H}, command.h ${_has_COMMAND_H}")

# The styles, compiled once and shared by the plugin and the launcher (src/:
# styles and kernels; src/plugin/: the plugin entry and the registration of
# the styles; src/launcher/: lmp_granwave; src/compat/: shims for LAMMPS
# versions).
file(GLOB GRANWAVE_STYLE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pair_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/fix_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/compute_*.cpp)
add_library(granwave_styles OBJECT
  ${GRANWAVE_STYLE_SOURCES}
  src/plugin/granwave_register.cpp
  src/lattice_state.cpp)
target_include_directories(granwave_styles PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plugin
  ${CMAKE_CURRENT_SOURCE_DIR}/src/launcher
  ${CMAKE_CURRENT_SOURCE_DIR}/src/compat
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(granwave_styles PUBLIC
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_COMPILE_DEFINITIONS> ${GRANWAVE_LAMMPS_DEFINITIONS})
target_link_libraries(granwave_styles PUBLIC MPI::MPI_CXX Eigen3::Eigen)
if(NOT GRANWAVE_LAMMPS_FMT)
  target_sources(granwave_styles PRIVATE src/compat/lammps_fmt_compat.cpp)
  target_compile_options(granwave_styles PUBLIC -include ${CMAKE_CURRENT_SOURCE_DIR}/src/compat/lammps_fmt_compat.h)
  target_link_libraries(granwave_styles PUBLIC fmt::fmt)
endif()

# The four-bond loop of pair hertz/lattice and fix gear5's two-atom pass,
# compiled for AVX2 and chosen at run time on CPUs that have it; everything
# else stays baseline x86-64. Their own object library: the translation
# units see no LAMMPS header, so no AVX2 copy of a shared inline function
# can reach the rest of the build (ctest avx2_objects_self_contained).
set(GRANWAVE_OBJECTS $<TARGET_OBJECTS:granwave_styles>)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_library(granwave_avx2 OBJECT src/hertz_bonds_avx2.cpp src/gear5_atoms_avx2.cpp)
  target_include_directories(granwave_avx2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(granwave_avx2 PUBLIC GRANWAVE_AVX2)
  target_compile_options(granwave_avx2 PRIVATE -mavx2)
  target_compile_definitions(granwave_styles PUBLIC GRANWAVE_AVX2)
  list(APPEND GRANWAVE_OBJECTS $<TARGET_OBJECTS:granwave_avx2>)
endif()

# Plugin for LAMMPS builds with the PLUGIN package; it must not link liblammps,
# the host process provides it.
# (its second entry point, granwave_register_styles, enters the styles into
# a LAMMPS instance without PLUGIN, e.g. from Python: launcher_plugin.cpp)
add_library(granwaveplugin MODULE src/plugin/granwave_plugin.cpp src/launcher/launcher_plugin.cpp
            ${GRANWAVE_OBJECTS})
target_link_libraries(granwaveplugin PRIVATE granwave_styles ${CMAKE_DL_LIBS})
set_target_properties(granwaveplugin PROPERTIES PREFIX "" SUFFIX ".so")

# Launcher: Debian's lmp plus granwave's styles and a `plugin` command.
add_executable(lmp_granwave src/launcher/lmp_granwave.cpp src/launcher/launcher_plugin.cpp ${GRANWAVE_OBJECTS})
target_link_libraries(lmp_granwave PRIVATE granwave_styles LAMMPS::lammps ${CMAKE_DL_LIBS})

enable_testing()
add_subdirectory(tests)
