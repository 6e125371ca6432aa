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
file(GLOB test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${test_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
