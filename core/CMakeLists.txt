# hexamill_core: the machine (G-code, kinematics, motion, validation, control, machine files)
# Plain C++20 + Eigen + nlohmann-json: no Qt.

file(READ "${PROJECT_SOURCE_DIR}/resources/machines/paper.json" HEXAMILL_PAPER_JSON)
configure_file(machine/default_machine_json.cpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/default_machine_json.cpp" @ONLY)
set(HEXAMILL_VERSION "${PROJECT_VERSION}")
configure_file(common/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/hexamill/version.h"
               @ONLY)
# Re-run configure when the machine file changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${PROJECT_SOURCE_DIR}/resources/machines/paper.json")

# Each pipeline stage lists its own sources.
include(gcode/sources.cmake)
include(motion/sources.cmake)
include(validate/sources.cmake)
include(control/sources.cmake)

add_library(hexamill_core STATIC
    ${HEXAMILL_GCODE_SOURCES}
    ${HEXAMILL_MOTION_SOURCES}
    ${HEXAMILL_VALIDATE_SOURCES}
    ${HEXAMILL_CONTROL_SOURCES}
    common/diagnostic.cpp
    common/parallel.cpp
    common/format.cpp
    common/units.cpp
    machine/machine_model.cpp
    machine/machine_json_read.cpp
    machine/machine_json_write.cpp
    machine/model_check.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/generated/default_machine_json.cpp"
    kinematics/rotation.cpp
    kinematics/inverse_kinematics.cpp
    kinematics/jacobian.cpp
    kinematics/forward_kinematics.cpp
    kinematics/ik_batch.cpp
    kinematics/machine_check.cpp
)
add_library(hexamill::core ALIAS hexamill_core)
# The supported API: core/include/hexamill/<stage>/ (#include "hexamill/<stage>/x.h").
# Everything else under core/<stage>/ is internal to the library.
target_include_directories(hexamill_core
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Core's own unit tests, fuzzers and benchmarks test internals too: they link this.
add_library(hexamill_core_internal INTERFACE)
add_library(hexamill::core_internal ALIAS hexamill_core_internal)
target_include_directories(hexamill_core_internal INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(hexamill_core_internal INTERFACE hexamill_core)
target_compile_features(hexamill_core PUBLIC cxx_std_20)
target_link_libraries(hexamill_core
    PUBLIC Eigen3::Eigen Threads::Threads
    PRIVATE nlohmann_json::nlohmann_json hexamill::warnings hexamill::sanitizers)
# Sanitizer flags must reach every object linked with the core.
target_link_libraries(hexamill_core INTERFACE hexamill::sanitizers)
set_target_properties(hexamill_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The batched IK kernel is written to be vectorised: give it the full optimiser in every build
# type, without errno and FP-exception side effects (they block vectorising sqrt and the
# selects) - not -ffast-math: the results stay IEEE and equal to the scalar path's.
# The scalar IK: without errno, sqrt is one instruction (no branch to the library for a
# negative argument, which a sum of squares never is); the results are the same.
set_source_files_properties(kinematics/inverse_kinematics.cpp PROPERTIES
                            COMPILE_OPTIONS "-fno-math-errno" SKIP_UNITY_BUILD_INCLUSION ON)
# legRates()'s kernels (AVX-512F, AVX2, baseline, chosen at run time): no FMA contraction, so
# that every lane rounds as the scalar loop does (the AVX-512 target would allow FMA), and no
# errno, so that the lanes' sqrt is one instruction.
set_source_files_properties(motion/leg_rates.cpp PROPERTIES
                            COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off"
                            SKIP_UNITY_BUILD_INCLUSION ON)
set(HEXAMILL_IK_FLAGS -O3 -fno-math-errno -fno-trapping-math -ffp-contract=fast)
set_source_files_properties(kinematics/ik_batch.cpp PROPERTIES COMPILE_OPTIONS "${HEXAMILL_IK_FLAGS}"
                            SKIP_UNITY_BUILD_INCLUSION ON)
# x86-64 with GCC or Clang: the AVX2 kernel (a target attribute in ik_batch.cpp) and the AVX-512
# one, in a unit of its own compiled for AVX-512 (only its kernel function is reached, and only
# after the run-time check in ik_batch.cpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_sources(hexamill_core PRIVATE kinematics/ik_batch_avx512.cpp)
    set_source_files_properties(kinematics/ik_batch.cpp PROPERTIES
                                COMPILE_DEFINITIONS HEXAMILL_IK_X86_KERNELS)
    set_source_files_properties(kinematics/ik_batch_avx512.cpp PROPERTIES
        COMPILE_OPTIONS "${HEXAMILL_IK_FLAGS};-mavx512f;-mavx512dq;-mavx512vl;-mfma;-mavx2;-mprefer-vector-width=512"
        SKIP_UNITY_BUILD_INCLUSION ON)
endif()
