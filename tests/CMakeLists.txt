# Qt Test suites, one executable per file, run by CTest. Core tests need only QtCore + QtTest;
# UI tests run offscreen (QT_QPA_PLATFORM=offscreen) unless they say otherwise.

set(HEXAMILL_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(HEXAMILL_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# hexamill_add_test(<name> SOURCES ... [LIBS ...] [LABELS ...] [ENVIRONMENT ...] [TIMEOUT s])
function(hexamill_add_test name)
    cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE hexamill::core_internal hexamill::cli Qt6::Test Qt6::Core ${T_LIBS}
                                          hexamill::warnings hexamill::sanitizers)
    target_include_directories(${name} PRIVATE "${HEXAMILL_TESTS_DIR}")
    target_compile_definitions(${name} PRIVATE
        HEXAMILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        HEXAMILL_TEST_DATA_DIR="${HEXAMILL_TEST_DATA_DIR}"
        HEXAMILL_BINARY="$<TARGET_FILE:hexamill>")
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    add_dependencies(${name} hexamill)
    add_test(NAME ${name} COMMAND ${name})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 300)
    endif()
    set_tests_properties(${name} PROPERTIES
        LABELS "${T_LABELS}"
        TIMEOUT ${T_TIMEOUT}
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${T_ENVIRONMENT}")
endfunction()

add_subdirectory(core)
add_subdirectory(oracle)
add_subdirectory(linuxcnc)
if(HEXAMILL_BUILD_UI)
    add_subdirectory(ui)
    add_subdirectory(tools)
endif()
