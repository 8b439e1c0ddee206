# GUI tests: offscreen (QT_QPA_PLATFORM=offscreen) unless a test runs under xvfb-run itself.
hexamill_add_test(tst_mainwindow SOURCES tst_mainwindow.cpp LIBS hexamill::ui LABELS ui
                  TIMEOUT 900)
include(view3d.cmake)
include(screen_fit.cmake)
include(charts.cmake)
include(translations.cmake)
hexamill_add_test(tst_ngc SOURCES tst_ngc.cpp LIBS hexamill::ui LABELS ui)
hexamill_add_test(tst_manual SOURCES tst_manual.cpp LIBS hexamill::ui LABELS ui TIMEOUT 600)
hexamill_add_test(tst_operator_screen SOURCES tst_operator_screen.cpp LIBS hexamill::ui
                  LABELS ui TIMEOUT 600)
# Autosave and crash recovery (issue 16, item 11); the Help menu and the welcome page (item 9).
hexamill_add_test(tst_autosave SOURCES tst_autosave.cpp session_prompter.h LIBS hexamill::ui
                  LABELS ui)
hexamill_add_test(tst_help SOURCES tst_help.cpp session_prompter.h LIBS hexamill::ui LABELS ui)
hexamill_add_test(tst_coords SOURCES tst_coords.cpp LIBS hexamill::ui LABELS ui TIMEOUT 600)
# The validation panel's plain words and "what to do" hints, on real validations.
hexamill_add_test(tst_validation_panel SOURCES tst_validation_panel.cpp LIBS hexamill::ui
                  LABELS ui)
# The main window driving LinuxCNC through the fake linuxcncrsh of tests/linuxcnc (issue 18
# item 2): connect, refusals, the run controls as rsh commands, errors, passwords. Fast.
if(TARGET hexamill_linuxcnc)
    hexamill_add_test(tst_linuxcnc_gui SOURCES tst_linuxcnc_gui.cpp
                      ${PROJECT_SOURCE_DIR}/tests/linuxcnc/fake_rsh_server.h
                      LIBS hexamill::ui Qt6::Network LABELS "ui;linuxcnc" TIMEOUT 60)
    target_include_directories(tst_linuxcnc_gui PRIVATE ${PROJECT_SOURCE_DIR}/tests/linuxcnc)
endif()
# The same window on the real LinuxCNC (tests/linuxcnc/check_gui.py starts it headless on the
# export and runs `tst_linuxcnc_gui realLinuxcnc`): connect, machine on, home, open, validate,
# Cycle Start, Feed Hold, Resume, the end. Skipped without LinuxCNC (fails in CI).
find_package(Python3 COMPONENTS Interpreter)
if(TARGET tst_linuxcnc_gui AND Python3_FOUND)
    add_test(NAME linuxcnc_gui
             COMMAND ${CMAKE_COMMAND} -E env "HEXAMILL_ORACLE_REQUIRE=$ENV{CI}"
                     ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/tests/linuxcnc/check_gui.py"
                     --hexamill $<TARGET_FILE:hexamill>
                     --gui-test $<TARGET_FILE:tst_linuxcnc_gui> --timeout 80
                     --report "${CMAKE_CURRENT_BINARY_DIR}/linuxcnc_gui.json")
    # 80 s for start-up and the run + at most ~75 s of forced shutdown: under 180 s.
    set_tests_properties(linuxcnc_gui PROPERTIES
                         LABELS "linuxcnc;slow;ui" TIMEOUT 180 SKIP_RETURN_CODE 77
                         RESOURCE_LOCK linuxcnc)
endif()
# The stock in 3D (issue 16 item 10): entity transforms, the analysis's choice, the dialog.
hexamill_add_test(tst_stock_view SOURCES tst_stock_view.cpp LIBS hexamill::ui LABELS ui view3d
                  TIMEOUT 120)
