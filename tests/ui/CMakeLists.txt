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
# The stock in 3D (issue 16 item 10): entity transforms, the analysis's choice, the dialog.
hexamill_add_test(tst_stock_view SOURCES tst_stock_view.cpp LIBS hexamill::ui LABELS ui view3d
                  TIMEOUT 120)
