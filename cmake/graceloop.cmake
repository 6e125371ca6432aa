# Helpers that keep every domain library and test alike.
#
# graceloop_library(NAME SOURCES a.cpp ... DEPS graceloop::core ...)
#   builds the static library graceloop_NAME (alias graceloop::NAME) from
#   lib/NAME; headers are included as "NAME/header.hpp".
#   A library sees its own headers and, through DEPS, those of the libraries it declares:
#   its include root build/include/NAME holds one link, NAME -> lib/NAME, so including a
#   header of a domain that no library of the chain declares does not compile. A domain
#   reached only through another library's public DEPS would compile, so the test
#   house.includes_are_declared_dependencies (tests/house) requires every included domain
#   among the library's own DEPS.
function(graceloop_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(graceloop_${name} STATIC ${ARG_SOURCES})
  add_library(graceloop::${name} ALIAS graceloop_${name})
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/lib/${name} ${root}/${name} SYMBOLIC)
  target_include_directories(graceloop_${name} PUBLIC ${root})
  target_link_libraries(graceloop_${name} PUBLIC ${ARG_DEPS})
endfunction()

# graceloop_test(NAME SOURCES t.cpp ... DEPS graceloop::x ... [LABELS l ...])
#   one GoogleTest executable; each TEST becomes a CTest case with label `unit`, or with the
#   first of LABELS (e.g. `data` for tests that read ../shared/data).
function(graceloop_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} graceloop::testing GTest::gtest)
  # One label per executable: gtest_discover_tests (CMake 3.25) cannot pass a list.
  set(labels unit)
  if(ARG_LABELS)
    list(GET ARG_LABELS 0 labels)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# graceloop_mpi_test(NAME RANKS n COMMAND exe args...)
#   runs a program under real mpiexec with n ranks (oversubscribed, root allowed:
#   CI runs as root on 2 cores).
function(graceloop_mpi_test name)
  cmake_parse_arguments(ARG "" "RANKS" "COMMAND;LABELS" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ARG_RANKS} --oversubscribe --allow-run-as-root
            -x OPENBLAS_NUM_THREADS=1 ${ARG_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS "mpi;${ARG_LABELS}" TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()
