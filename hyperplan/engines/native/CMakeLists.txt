# The native engine, hyperplan.engines.native._native (built by scikit-build-core,
# see [tool.scikit-build] in pyproject.toml). Without OMPL, FCL or OctoMap the
# extension is skipped with a message and the package installs as pure Python.
cmake_minimum_required(VERSION 3.18)
project(hyperplan_native LANGUAGES NONE)

# no C++ compiler: no native engine, but the package still installs
include(CheckLanguage)
check_language(CXX)
if(NOT CMAKE_CXX_COMPILER)
  message(WARNING "hyperplan: no C++ compiler found; not building the native engine. "
                  "The package installs with the Python engine only.")
  return()
endif()
enable_language(CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ompl QUIET)
find_package(fcl QUIET)
find_package(octomap QUIET)
find_package(Eigen3 QUIET NO_MODULE)

set(_missing "")
if(NOT ompl_FOUND AND NOT OMPL_FOUND)
  list(APPEND _missing "OMPL (apt-get install libompl-dev)")
endif()
if(NOT fcl_FOUND)
  list(APPEND _missing "FCL (apt-get install libfcl-dev)")
endif()
if(NOT octomap_FOUND)
  list(APPEND _missing "OctoMap (apt-get install liboctomap-dev)")
endif()
if(NOT Eigen3_FOUND)
  list(APPEND _missing "Eigen (apt-get install libeigen3-dev)")
endif()

if(_missing)
  string(REPLACE ";" ", " _missing "${_missing}")
  message(WARNING "hyperplan: not building the native engine, missing: ${_missing}. "
                  "The package installs with the Python engine only.")
  return()
endif()

# OMPL_LIBRARIES also names Boost's development libraries, which Debian's
# libompl-dev does not pull in; libompl.so itself records what it needs.
find_library(HYPERPLAN_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS})

# the Python headers (python3-dev) are not on every machine that has the C++ libraries
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_Development.Module_FOUND)
  message(WARNING "hyperplan: not building the native engine, missing: the Python headers "
                  "(apt-get install python3-dev). The package installs with the Python engine only.")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_native
  src/module.cpp
  src/world.cpp
  src/planning.cpp
  src/planners.cpp
  src/spheres.cpp
  src/motion.cpp
  src/simd.cpp)
# The sphere tests' min/max and the sines' selects over doubles vectorize only when the compiler may
# assume floating-point operations do not trap (they do not by default at run time).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/spheres.cpp src/simd.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
endif()
target_include_directories(_native PRIVATE ${OMPL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(_native PRIVATE ${HYPERPLAN_OMPL_LIBRARY} fcl ${OCTOMAP_LIBRARIES} Eigen3::Eigen)
message(STATUS "hyperplan: building the native engine against OMPL ${OMPL_VERSION}, FCL ${fcl_VERSION}, "
               "OctoMap ${octomap_VERSION}")

install(TARGETS _native LIBRARY DESTINATION hyperplan/engines/native)
