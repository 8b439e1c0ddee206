# Benchmarks (Google Benchmark), one executable per area. Built in Release by the bench
# preset; scripts/bench runs them all and prints every figure as JSON.
find_package(benchmark REQUIRED)

# hexamill_add_benchmark(<name> SOURCES ... [LIBS ...])
function(hexamill_add_benchmark name)
    cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${B_SOURCES})
    target_link_libraries(${name} PRIVATE hexamill::core_internal hexamill::cli benchmark::benchmark ${B_LIBS}
                                          hexamill::warnings)
    target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests"
                                               "${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_definitions(${name} PRIVATE HEXAMILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

include(parse.cmake)
include(view3d.cmake)
hexamill_add_benchmark(bench_kinematics SOURCES bench_kinematics.cpp)
hexamill_add_benchmark(bench_simulate SOURCES bench_simulate.cpp)
hexamill_add_benchmark(bench_validate SOURCES bench_validate.cpp program_generator.cpp)
# Bytes per area of one validation (counts the heap: its own operator new).
hexamill_add_benchmark(bench_memory SOURCES bench_memory.cpp program_generator.cpp)

# The GUI end to end: drop a 10^6-line program on the main window; time to validation and to the
# drawn path, worst event-loop gap (needs the ui library).
if(TARGET hexamill_ui)
    hexamill_add_benchmark(bench_gui_open SOURCES bench_gui_open.cpp program_generator.cpp
                           LIBS hexamill::ui)
    target_include_directories(bench_gui_open PRIVATE "${PROJECT_SOURCE_DIR}")
endif()
