cmake_minimum_required(VERSION 3.16)
project(granwave LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(LAMMPS REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

# Debian's LAMMPS headers expect the fmt v7 that is compiled into liblammps
# (and not shipped); lammps_fmt_compat.h adapts them to the system fmt and is
# force-included so every translation unit sees it before any LAMMPS header.
set(GRANWAVE_COMPAT ${CMAKE_CURRENT_SOURCE_DIR}/src/lammps_fmt_compat.h)

# The styles, compiled once and shared by the plugin and the launcher.
file(GLOB GRANWAVE_STYLE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pair_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/fix_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/compute_*.cpp)
add_library(granwave_styles OBJECT
  ${GRANWAVE_STYLE_SOURCES}
  src/granwave_register.cpp
  src/lammps_fmt_compat.cpp)
target_include_directories(granwave_styles PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(granwave_styles PUBLIC
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_COMPILE_DEFINITIONS>)
target_compile_options(granwave_styles PUBLIC -include ${GRANWAVE_COMPAT})
target_link_libraries(granwave_styles PUBLIC MPI::MPI_CXX fmt::fmt Eigen3::Eigen)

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
add_library(granwaveplugin MODULE src/granwave_plugin.cpp ${GRANWAVE_OBJECTS})
target_link_libraries(granwaveplugin PRIVATE granwave_styles)
set_target_properties(granwaveplugin PROPERTIES PREFIX "" SUFFIX ".so")

# Launcher: Debian's lmp plus granwave's styles and a `plugin` command.
add_executable(lmp_granwave src/lmp_granwave.cpp src/plugin.cpp ${GRANWAVE_OBJECTS})
target_link_libraries(lmp_granwave PRIVATE granwave_styles LAMMPS::lammps ${CMAKE_DL_LIBS})

enable_testing()
add_subdirectory(tests)
