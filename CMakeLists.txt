# graceloop: closed-loop simulation of GRACE-like gravimetry missions.
cmake_minimum_required(VERSION 3.25)
project(graceloop VERSION 0.1.0 DESCRIPTION "Closed-loop GRACE-like mission simulation" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Portable by default: the same binary runs on a cluster's login and compute nodes; its gravity
# kernels are compiled per instruction set and chosen at run time (lib/gravity/isa.hpp), so
# nodes with different CPUs agree to round-off (GRACELOOP_ISA forces one path). Native code
# everywhere (-march=native) only on request (preset `native`); docs/performance.md says which
# build each figure comes from.
option(GRACELOOP_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(GRACELOOP_TESTS "Build the tests" ON)
option(GRACELOOP_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; preset fuzz, tools/run-fuzzers)" OFF)
option(GRACELOOP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (preset asan)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # -Wpsabi: the 4-double vector helpers of gravity/kernels.cpp pass vectors by value, whose
  # calling convention differs with and without AVX; they have internal linkage in each
  # instruction-set copy and never cross a translation unit, so the note is moot.
  add_compile_options(-Wno-restrict -Wno-psabi)
endif()
# The C API of MPI only (OpenMPI would otherwise pull in its removed C++ bindings).
add_compile_definitions(OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
if(GRACELOOP_NATIVE)
  add_compile_options(-march=native)
endif()
if(GRACELOOP_FUZZ)
  # Coverage for libFuzzer in every library, and the sanitizers that turn bugs into findings.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRACELOOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- Dependencies (all Debian packages; tools/install-deps installs them) ----
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C)
# Debian's scalapack-config.cmake points at a wrong path: use pkg-config.
pkg_check_modules(SCALAPACK REQUIRED IMPORTED_TARGET scalapack-openmpi)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "graceloop needs parallel HDF5 (Debian: libhdf5-openmpi-dev); found a serial HDF5 at ${HDF5_INCLUDE_DIRS}")
endif()
find_package(SUNDIALS 6 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# ---- The report scripts' Python: the first python3 with h5py and matplotlib ----
include(GNUInstallDirs)
set(GRACELOOP_PYTHON "" CACHE FILEPATH "Python 3 with h5py and matplotlib for the report scripts (empty: found now; GRACELOOP_PYTHON in the environment overrides it at run time)")
if(NOT GRACELOOP_PYTHON)
  find_program(GRACELOOP_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(GRACELOOP_PATH_PYTHON3 python3)
  foreach(candidate ${GRACELOOP_SYSTEM_PYTHON3} ${GRACELOOP_PATH_PYTHON3})
    execute_process(COMMAND ${candidate} -c "import h5py, matplotlib" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(GRACELOOP_PYTHON ${candidate} CACHE FILEPATH "Python 3 with h5py and matplotlib for the report scripts" FORCE)
      break()
    endif()
  endforeach()
endif()
if(NOT GRACELOOP_PYTHON)
  message(WARNING "no python3 with h5py and matplotlib found (Debian: python3-h5py python3-matplotlib): the report stage will not run")
  set(graceloop_python python3)
else()
  set(graceloop_python ${GRACELOOP_PYTHON})
endif()
message(STATUS "report scripts' Python: ${graceloop_python}")

# ---- Version and git commit, refreshed at every build ----
add_custom_target(graceloop_version_file
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DDST=${CMAKE_BINARY_DIR}/generated/graceloop_version.hpp
          -DVERSION=${PROJECT_VERSION} -DPYTHON=${graceloop_python} -DDATADIR=${CMAKE_INSTALL_DATADIR}
          -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/graceloop_version.hpp
  COMMENT "Reading the git commit")

if(GRACELOOP_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

include(cmake/graceloop.cmake)
add_subdirectory(lib)
add_subdirectory(apps)

if(GRACELOOP_TESTS)
  add_subdirectory(tests)
endif()
