cmake_minimum_required(VERSION 3.25)

project(HexaMill
    VERSION 0.1.0
    DESCRIPTION "CNC HMI and machine simulator for a five-axis Stewart-platform milling machine"
    HOMEPAGE_URL "https://github.com/hexamill/hexamill"
    LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HEXAMILL_BUILD_UI "Build the Qt user interface (off: core, CLI and core tests only)" ON)
option(HEXAMILL_BUILD_TESTS "Build the test suites" ON)
option(HEXAMILL_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" OFF)
option(HEXAMILL_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(HEXAMILL_WERROR "Treat compiler warnings as errors (CI)" OFF)
set(HEXAMILL_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address;undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HexamillWarnings)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

if(HEXAMILL_BUILD_UI OR HEXAMILL_BUILD_TESTS)
    # Core tests use Qt Test (QtCore only); the UI needs the rest.
    set(_qt_components Core Test)
    if(HEXAMILL_BUILD_UI)
        list(APPEND _qt_components Gui Widgets Concurrent PrintSupport Svg Network
             3DCore 3DRender 3DExtras 3DInput 3DLogic LinguistTools)
    endif()
    find_package(Qt6 6.4 REQUIRED COMPONENTS ${_qt_components})
    if(HEXAMILL_BUILD_UI)
        # QCustomPlotQt6's config needs Qt6::PrintSupport found first.
        find_package(QCustomPlotQt6 REQUIRED)
        qt_standard_project_setup()
    endif()
endif()

if(HEXAMILL_BUILD_TESTS)
    enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(linuxcnc)
if(HEXAMILL_BUILD_UI)
    add_subdirectory(ui)
endif()
add_subdirectory(app)
if(HEXAMILL_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(HEXAMILL_BUILD_BENCHMARKS)
    add_subdirectory(tests/bench)
endif()
if(HEXAMILL_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)
