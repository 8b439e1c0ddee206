# hexamill_linuxcnc: LinuxCNC driven over linuxcncrsh (its TCP text protocol) - the client
# (Qt Core + Network, event-driven, no GUI), the consistency check, the following-error
# matching and the headless `hexamill run`. The GUI back-end builds on the same client.
# Without Qt Network the library and `hexamill run` are left out.
find_package(Qt6 6.4 QUIET COMPONENTS Core Network)
if(NOT Qt6Network_FOUND)
    message(STATUS "Qt6 Network not found: no hexamill_linuxcnc, no `hexamill run`")
    return()
endif()
add_library(hexamill_linuxcnc STATIC
    consistency.cpp
    following.cpp
    linuxcnc_machine.cpp
    rsh_client.cpp
    run_command.cpp
)
add_library(hexamill::linuxcnc ALIAS hexamill_linuxcnc)
target_include_directories(hexamill_linuxcnc PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hexamill_linuxcnc
    PUBLIC hexamill::core hexamill::cli Qt6::Core Qt6::Network
    PRIVATE nlohmann_json::nlohmann_json hexamill::warnings hexamill::sanitizers)
target_compile_definitions(hexamill_linuxcnc PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_FOREACH)
set_target_properties(hexamill_linuxcnc PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
