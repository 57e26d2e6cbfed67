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

# collision: vamp. VAMP's header-only C++ comes from the vamp-planner sdist that
# `python -m hyperplan.robot.models` (setup.sh, before this build) unpacks into the model cache;
# it is never part of this repository. Without the headers, pdqsort or an x86-64 compiler that
# takes AVX2/FMA, the engine is built without it and `collision: vamp` is refused in one line.
if(DEFINED ENV{HYPERPLAN_CACHE} AND NOT "$ENV{HYPERPLAN_CACHE}" STREQUAL "")
  set(_hp_cache "$ENV{HYPERPLAN_CACHE}")
else()
  set(_hp_cache "$ENV{HOME}/.cache/hyperplan")
endif()
set(_hp_vamp_default "${_hp_cache}/models/vamp-planner-0.6.4/vamp/include")
if(DEFINED ENV{HYPERPLAN_VAMP_INCLUDE} AND NOT "$ENV{HYPERPLAN_VAMP_INCLUDE}" STREQUAL "")
  set(_hp_vamp_default "$ENV{HYPERPLAN_VAMP_INCLUDE}")
endif()
set(HYPERPLAN_VAMP_INCLUDE "${_hp_vamp_default}" CACHE PATH
    "the folder holding vamp/robots/fetch.hh (VAMP's headers, from the vamp-planner 0.6.4 sdist)")
set(HYPERPLAN_VAMP OFF)
set(_vamp_missing "")
if(NOT EXISTS "${HYPERPLAN_VAMP_INCLUDE}/vamp/robots/fetch.hh")
  list(APPEND _vamp_missing "VAMP's headers in ${HYPERPLAN_VAMP_INCLUDE} (python -m hyperplan.robot.models)")
endif()
find_path(HYPERPLAN_PDQSORT_INCLUDE pdqsort.h)
if(NOT HYPERPLAN_PDQSORT_INCLUDE)
  list(APPEND _vamp_missing "pdqsort (apt-get install pdqsort-dev)")
endif()
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" HYPERPLAN_CXX_AVX2)
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" OR NOT HYPERPLAN_CXX_AVX2)
  list(APPEND _vamp_missing "an x86-64 compiler that takes -mavx2 -mfma")
endif()
set(_vamp_sources "")
if(_vamp_missing)
  string(REPLACE ";" ", " _vamp_missing "${_vamp_missing}")
  message(WARNING "hyperplan: building the native engine without collision: vamp, missing: ${_vamp_missing}")
else()
  set(HYPERPLAN_VAMP ON)
  set(_vamp_sources src/vamp_fetch.cpp src/vamp_baxter.cpp src/vamp_panda.cpp src/vamp_ur5.cpp)
endif()

# The VAMP units go last: an inline function (of the standard library, of Eigen) that they and
# the other units both emit is then linked in its first, non-AVX2 copy, so code outside VAMP
# never runs an AVX2 instruction on a CPU without it.
pybind11_add_module(_native
  src/module.cpp
  src/world.cpp
  src/planning.cpp
  src/planners.cpp
  src/spheres.cpp
  src/motion.cpp
  src/simd.cpp
  src/vamp.cpp
  ${_vamp_sources})
if(HYPERPLAN_VAMP)
  # VAMP's own release flags (its cmake/CompilerSettings.cmake), with AVX2/FMA instead of -march=native
  set(_vamp_includes "${HYPERPLAN_VAMP_INCLUDE}")
  # (a system folder as -I would break the standard headers' #include_next)
  if(NOT HYPERPLAN_PDQSORT_INCLUDE MATCHES "^/usr(/local)?/include/?$")
    list(APPEND _vamp_includes "${HYPERPLAN_PDQSORT_INCLUDE}")
  endif()
  set_source_files_properties(${_vamp_sources} PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-O3;-fno-math-errno;-fno-signed-zeros;-fno-trapping-math;-fno-rounding-math;-ffp-contract=fast;-Wno-ignored-attributes"
    INCLUDE_DIRECTORIES "${_vamp_includes}")
  set_source_files_properties(src/vamp.cpp PROPERTIES COMPILE_DEFINITIONS HP_VAMP)
  message(STATUS "hyperplan: collision: vamp from ${HYPERPLAN_VAMP_INCLUDE}")
endif()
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
