# hexamill_ui: Qt Widgets HMI (main window, editor, diagnostics, 3D view, charts, DRO,
# run controls, settings) and the worker-thread controller that runs core simulations.

include(view3d/sources.cmake)
include(charts/sources.cmake)

add_library(hexamill_ui STATIC
    analysis.cpp analysis.h background_task.h
    application.cpp application.h autosave.cpp autosave.h
    budget/budget_controller.cpp budget/budget_controller.h
    budget/budget_panel.cpp budget/budget_panel.h
    dro_panel.cpp dro_panel.h
    format.cpp format.h
    large_file_reader.cpp large_file_reader.h
    linuxcnc_backend.cpp linuxcnc_backend.h machine_backend.h
    machine_readout.cpp machine_readout.h
    main_window.cpp main_window.h main_window_files.cpp main_window_layout.cpp
    main_window_linuxcnc.cpp main_window_manual.cpp main_window_offsets.cpp
    main_window_session.cpp main_window_stock.cpp
    manual_control.cpp manual_control.h
    mdi_panel.cpp mdi_panel.h jog_panel.cpp jog_panel.h modal_state_bar.cpp modal_state_bar.h
    password_store.cpp password_store.h
    placement_controller.cpp placement_controller.h
    program_session.cpp program_session.h
    program_document.cpp program_document.h
    prompter.cpp prompter.h
    run_from_line_controller.cpp run_from_line_controller.h
    run_controls.cpp run_controls.h
    run_panel.cpp run_panel.h
    screen_fit.cpp screen_fit.h
    simulation_backend.cpp simulation_backend.h
    simulation_controller.cpp simulation_controller.h
    diagnostics/diagnostics_model.cpp diagnostics/diagnostics_model.h
    diagnostics/diagnostics_panel.cpp diagnostics/diagnostics_panel.h
    editor/gcode_highlighter.cpp editor/gcode_highlighter.h
    editor/large_program_view.cpp editor/large_program_view.h editor/line_diagnostics.h
    editor/program_editor.cpp editor/program_editor.h
    editor/source_viewer.cpp editor/source_viewer.h
    help/help_dialog.cpp help/help_dialog.h help/welcome_page.cpp help/welcome_page.h help/help.qrc
    settings/linuxcnc_dialog.cpp settings/linuxcnc_dialog.h
    settings/machine_dialog.cpp settings/machine_dialog.h
    settings/preferences_dialog.cpp settings/preferences_dialog.h
    settings/tool_table.cpp settings/tool_table.h
    settings/stock_dialog.cpp settings/stock_dialog.h
    settings/work_offsets_dialog.cpp settings/work_offsets_dialog.h
    ui.qrc
    ${HEXAMILL_UI_VIEW3D_SOURCES}
    ${HEXAMILL_UI_CHARTS_SOURCES}
    main_window_linuxcnc_manual.cpp # (last: the unity batches before it stay as they were)
)
add_library(hexamill::ui ALIAS hexamill_ui)
target_include_directories(hexamill_ui PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hexamill_ui
    PUBLIC hexamill::core Qt6::Widgets Qt6::Gui Qt6::Core Qt6::Concurrent Qt6::PrintSupport
           Qt6::Svg Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::3DLogic
           QCustomPlotQt6::QCustomPlotQt6
    PRIVATE hexamill::warnings hexamill::sanitizers hexamill_qt_strict
            hexamill::core_internal) # the Help menu lists the interpreter's code table
# The welcome page of a development build finds the examples in the source tree. Only on that
# file (which leaves the unity batches): an absolute path on the whole target would make every
# unit's ccache key depend on where the checkout is, so no clone or worktree could share objects.
set_source_files_properties(help/welcome_page.cpp PROPERTIES
    COMPILE_DEFINITIONS "HEXAMILL_SOURCE_EXAMPLES_DIR=\"${PROJECT_SOURCE_DIR}/resources/examples\"")
set_target_properties(hexamill_ui PROPERTIES AUTOMOC ON AUTORCC ON)
# LinuxCNC as a back-end (Machine ▸ Connect to LinuxCNC…): the linuxcncrsh client of linuxcnc/.
target_link_libraries(hexamill_ui PUBLIC hexamill::linuxcnc)
# The linuxcncrsh passwords go in the system keyring (QtKeychain, Debian: qtkeychain-qt6-dev).
# Without it HexaMill builds, stores no password, and says so in the Connect dialog.
find_package(Qt6Keychain QUIET)
if(Qt6Keychain_FOUND)
    target_link_libraries(hexamill_ui PRIVATE Qt6Keychain::Qt6Keychain)
    target_compile_definitions(hexamill_ui PRIVATE HEXAMILL_WITH_KEYCHAIN)
    set_property(GLOBAL PROPERTY HEXAMILL_WITH_KEYCHAIN ON) # the DEB depends on it
else()
    message(STATUS "QtKeychain (qtkeychain-qt6-dev) not found: LinuxCNC passwords are not stored")
endif()

# Translations: .ts sources in translations/, compiled and embedded under :/i18n.
include(${PROJECT_SOURCE_DIR}/translations/translations.cmake)
