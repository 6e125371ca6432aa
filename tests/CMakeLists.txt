# Tests: one folder per domain, mirroring lib/. Labels: unit (default), mpi (run under
# mpiexec), data (needs ../shared/data), bench (benchmarks, excluded from the default run).
include(GoogleTest)
# The data directory that script tests pass to the programs they run: GRACELOOP_DATA at
# configure time, else ../shared/data beside the source tree (as lib/core/datadir does).
if(DEFINED ENV{GRACELOOP_DATA})
  set(graceloop_test_data $ENV{GRACELOOP_DATA})
else()
  get_filename_component(graceloop_test_data ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
endif()
# Test programs are compiled at -O1 in optimised builds: every fresh clone builds them to run
# them once, and their heavy work is in the libraries (-O3). -O1 takes about 0.75 of -O3's
# compile time on these files (docs/performance.md, "Test suite and CI"). Benchmarks keep the
# build type's flags (graceloop_benchmark below).
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  add_compile_options(-O1)
endif()
# A benchmark program: compiled with the build type's own optimisation level (Release -O3), not
# the tests' -O1; a build type without one (Debug) leaves it unoptimised like the rest.
function(graceloop_benchmark name)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  string(REGEX MATCH "-O[0-3sg]" level "${CMAKE_CXX_FLAGS_${config}}")
  if(level)
    target_compile_options(${name} PRIVATE ${level})
  endif()
endfunction()
# Tests that take more than ~7 s state their time on 2 cores (seconds, measured) as COST: ctest
# starts the costliest first, and a fresh clone has no CTestCostData yet, so without it the
# slowest tests, declared late (slurm/), ran alone at the end while the other core idled.
file(GLOB test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${test_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
