# GeographicLib (an independent spherical-harmonic implementation) is the reference of the
# synthesis tests and the benchmark; it is linked here only, never in the program.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
graceloop_test(test_gravity SOURCES test_icgem.cpp test_field.cpp test_basis.cpp test_probe.cpp reference.cpp
  DEPS graceloop::gravity PkgConfig::GEOGRAPHICLIB nlohmann_json::nlohmann_json GTest::gtest_main LABELS data)
# test_probe runs the graceloop executable
add_dependencies(test_gravity graceloop)
target_compile_definitions(test_gravity PRIVATE GRACELOOP_EXE="$<TARGET_FILE:graceloop>")
add_executable(bench_gravity bench_gravity.cpp reference.cpp)
graceloop_benchmark(bench_gravity)
target_link_libraries(bench_gravity PRIVATE graceloop::gravity graceloop::testing PkgConfig::GEOGRAPHICLIB)
add_test(NAME gravity.bench COMMAND bench_gravity)
set_tests_properties(gravity.bench PROPERTIES LABELS bench)
# The kernel paths (gravity/isa.hpp) against each other, on synthetic fields (label unit).
graceloop_test(test_gravity_isa SOURCES test_isa.cpp reference.cpp
  DEPS graceloop::gravity PkgConfig::GEOGRAPHICLIB GTest::gtest_main)
# The kernel copies' object files share no symbol and run nothing at start-up. Not in the
# sanitizer builds: their instrumentation adds its own globals and a module constructor to
# every object file.
if(NOT GRACELOOP_SANITIZE AND NOT GRACELOOP_FUZZ)
  set(kernel_objects "")
  set(kernel_baseline "")
  foreach(isa avx512 avx2 sse2 native)
    if(TARGET graceloop_gravity_kernels_${isa})
      list(APPEND kernel_objects "$<TARGET_OBJECTS:graceloop_gravity_kernels_${isa}>")
    endif()
  endforeach()
  if(TARGET graceloop_gravity_kernels_sse2)
    set(kernel_baseline "-DBASELINE=$<TARGET_OBJECTS:graceloop_gravity_kernels_sse2>")
  endif()
  string(JOIN "|" kernel_objects ${kernel_objects})
  add_test(NAME gravity.kernel_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP} "-DOBJECTS=${kernel_objects}" ${kernel_baseline}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/kernel_symbols.cmake)
  set_tests_properties(gravity.kernel_symbols PROPERTIES LABELS unit)
endif()
