# The main window on real screen sizes and scalings: under xvfb-run with the xcb platform and
# a window manager (with_window_manager.sh), one test per screen size and QT_SCALE_FACTOR.
add_executable(tst_screen_fit tst_screen_fit.cpp)
target_link_libraries(tst_screen_fit PRIVATE hexamill::core_internal hexamill::cli hexamill::ui
                                             Qt6::Test Qt6::Core hexamill::warnings
                                             hexamill::sanitizers)
target_include_directories(tst_screen_fit PRIVATE "${HEXAMILL_TESTS_DIR}")
target_compile_definitions(tst_screen_fit PRIVATE HEXAMILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(tst_screen_fit PROPERTIES AUTOMOC ON)
if(HEXAMILL_XVFB_RUN)
    foreach(_size 1024x600 1280x720 1366x768)
        foreach(_scale 1 1.5 2)
            string(REPLACE "." "_" _scale_name "${_scale}")
            add_test(NAME tst_screen_fit_${_size}_x${_scale_name}
                     COMMAND ${HEXAMILL_XVFB_RUN} -a -s "-screen 0 ${_size}x24"
                             "${CMAKE_CURRENT_SOURCE_DIR}/with_window_manager.sh"
                             $<TARGET_FILE:tst_screen_fit> windowAndRunControlsOnScreen)
            set_tests_properties(tst_screen_fit_${_size}_x${_scale_name} PROPERTIES
                LABELS "ui;xvfb;screen"
                TIMEOUT 180
                ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=${_scale}")
        endforeach()
    endforeach()
    # The translations on the common laptop screen: the German words are the longest.
    foreach(_language de id)
        add_test(NAME tst_screen_fit_1280x720_${_language}
                 COMMAND ${HEXAMILL_XVFB_RUN} -a -s "-screen 0 1280x720x24"
                         "${CMAKE_CURRENT_SOURCE_DIR}/with_window_manager.sh"
                         $<TARGET_FILE:tst_screen_fit> windowAndRunControlsOnScreen)
        set_tests_properties(tst_screen_fit_1280x720_${_language} PROPERTIES
            LABELS "ui;xvfb;screen;i18n"
            TIMEOUT 180
            ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=1;HEXAMILL_TEST_LANGUAGE=${_language}")
    endforeach()
    # A dock layout saved on a 1920×1080 screen, restored on the laptop screen and at 150 %.
    foreach(_scale 1 1.5)
        string(REPLACE "." "_" _scale_name "${_scale}")
        add_test(NAME tst_screen_fit_saved_layout_1280x720_x${_scale_name}
                 COMMAND ${HEXAMILL_XVFB_RUN} -a -s "-screen 0 1280x720x24"
                         "${CMAKE_CURRENT_SOURCE_DIR}/with_window_manager.sh"
                         $<TARGET_FILE:tst_screen_fit> savedLayoutFitsOnlyItsScreen
                         savedLargeLayoutIsFitted)
        set_tests_properties(tst_screen_fit_saved_layout_1280x720_x${_scale_name} PROPERTIES
            LABELS "ui;xvfb;screen"
            TIMEOUT 180
            ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=${_scale}")
    endforeach()
endif()
