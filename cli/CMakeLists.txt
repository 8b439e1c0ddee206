# hexamill_cli: the headless commands (ik, fk, validate, interpret, simulate, workspace,
# export-linuxcnc) on top of the core's public API. No Qt.
add_library(hexamill_cli STATIC
    args.cpp
    cli.cpp
    commands_export.cpp
    commands_interpret.cpp
    commands_kinematics.cpp
    commands_simulate.cpp
    commands_validate.cpp
    export_linuxcnc.cpp
)
add_library(hexamill::cli ALIAS hexamill_cli)
target_include_directories(hexamill_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hexamill_cli
    PUBLIC hexamill::core
    PRIVATE nlohmann_json::nlohmann_json hexamill::warnings hexamill::sanitizers)
set_target_properties(hexamill_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
