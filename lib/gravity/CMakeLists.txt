# The hot loops (kernels.cpp) are compiled once per instruction set, each copy in its own
# namespace isa_<path> (gravity/isa.hpp): AVX-512, AVX2 + FMA and the x86-64 baseline in the
# portable build, chosen at run time; the native build (GRACELOOP_NATIVE) has one copy,
# compiled like everything else with -march=native.
if(GRACELOOP_NATIVE)
  set(graceloop_gravity_isas native)
else()
  set(graceloop_gravity_isas avx512 avx2 sse2)
endif()
set(graceloop_gravity_isa_flags_avx512 -mavx512f -mavx512dq -mavx512vl -mavx512bw -mavx2 -mfma)
set(graceloop_gravity_isa_flags_avx2 -mavx2 -mfma)
set(graceloop_gravity_isa_flags_sse2 "")
set(graceloop_gravity_isa_flags_native "")
set(kernel_objects "")
foreach(isa ${graceloop_gravity_isas})
  add_library(graceloop_gravity_kernels_${isa} OBJECT kernels.cpp)
  target_compile_definitions(graceloop_gravity_kernels_${isa} PRIVATE GRACELOOP_ISA_NS=isa_${isa})
  target_compile_options(graceloop_gravity_kernels_${isa} PRIVATE ${graceloop_gravity_isa_flags_${isa}})
  target_include_directories(graceloop_gravity_kernels_${isa} PRIVATE ${PROJECT_BINARY_DIR}/include/gravity)
  list(APPEND kernel_objects $<TARGET_OBJECTS:graceloop_gravity_kernels_${isa}>)
endforeach()

graceloop_library(gravity
  SOURCES icgem.cpp solid.cpp basis.cpp field.cpp signal.cpp isa.cpp ${kernel_objects}
  DEPS graceloop::core Eigen3::Eigen PkgConfig::ERFA spdlog::spdlog)
target_compile_definitions(graceloop_gravity PRIVATE GRACELOOP_GRAVITY_NATIVE=$<BOOL:${GRACELOOP_NATIVE}>)
