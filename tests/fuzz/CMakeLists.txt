# libFuzzer targets (HEXAMILL_BUILD_FUZZERS=ON, clang; preset `fuzz`). Each target is built with
# -fsanitize=fuzzer plus the sanitizers of HEXAMILL_SANITIZE; the code under test (hexamill_core,
# through hexamill::sanitizers) gets -fsanitize=fuzzer-no-link, so libFuzzer's coverage
# instrumentation reaches it without a second main(). Run them with tests/fuzz/run-fuzzers.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HEXAMILL_BUILD_FUZZERS needs clang (libFuzzer); configure with the "
                        "`fuzz` preset or -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT HEXAMILL_SANITIZE)
    message(WARNING "Fuzzing without sanitizers finds crashes only; set "
                    "HEXAMILL_SANITIZE=address;undefined (the `fuzz` preset does)")
endif()

# Coverage instrumentation for everything that links the sanitizer flags (the core library).
target_compile_options(hexamill_sanitizers INTERFACE -fsanitize=fuzzer-no-link)

# hexamill_add_fuzzer(<name> <source>)
function(hexamill_add_fuzzer name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE hexamill::core_internal hexamill::cli hexamill::warnings
                                          hexamill::sanitizers)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

hexamill_add_fuzzer(fuzz_gcode_parse fuzz_gcode_parse.cpp)
hexamill_add_fuzzer(fuzz_validate fuzz_validate.cpp)
hexamill_add_fuzzer(fuzz_machine fuzz_machine.cpp)
add_custom_target(hexamill_fuzzers DEPENDS fuzz_gcode_parse fuzz_validate fuzz_machine)
