# 3D view tests.
hexamill_add_test(tst_view3d SOURCES tst_view3d.cpp LIBS hexamill::ui LABELS ui view3d
                  TIMEOUT 600)

# The rendered view under a virtual X server: built like the other tests, but run through
# xvfb-run with the xcb platform (Qt3D needs an OpenGL context; offscreen has none).
find_program(HEXAMILL_XVFB_RUN xvfb-run)
add_executable(tst_view3d_render tst_view3d_render.cpp)
target_link_libraries(tst_view3d_render PRIVATE hexamill::core_internal hexamill::cli hexamill::ui Qt6::Test Qt6::Core
                                                hexamill::warnings hexamill::sanitizers)
target_include_directories(tst_view3d_render PRIVATE "${HEXAMILL_TESTS_DIR}")
target_compile_definitions(tst_view3d_render PRIVATE
    HEXAMILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEXAMILL_TEST_DATA_DIR="${HEXAMILL_TEST_DATA_DIR}")
set_target_properties(tst_view3d_render PROPERTIES AUTOMOC ON)
if(HEXAMILL_XVFB_RUN)
    add_test(NAME tst_view3d_render
             COMMAND ${HEXAMILL_XVFB_RUN} -a -s "-screen 0 1280x800x24"
                     $<TARGET_FILE:tst_view3d_render>)
    set_tests_properties(tst_view3d_render PROPERTIES
        LABELS "ui;view3d;xvfb"
        TIMEOUT 300
        ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()

# The display level of detail (path_lod.cpp) is plain C++ over core, like the geometry builder:
# both are compiled in, so the test needs neither Qt3D nor the ui library.
add_executable(tst_path_lod tst_path_lod.cpp
               "${PROJECT_SOURCE_DIR}/ui/view3d/path_geometry.cpp"
               "${PROJECT_SOURCE_DIR}/ui/view3d/path_lod.cpp")
target_link_libraries(tst_path_lod PRIVATE hexamill::core_internal Qt6::Test Qt6::Core
                                           hexamill::warnings hexamill::sanitizers)
target_include_directories(tst_path_lod PRIVATE "${HEXAMILL_TESTS_DIR}" "${PROJECT_SOURCE_DIR}")
set_target_properties(tst_path_lod PROPERTIES AUTOMOC ON)
add_test(NAME tst_path_lod COMMAND tst_path_lod)
set_tests_properties(tst_path_lod PROPERTIES LABELS "ui;view3d" TIMEOUT 60
                                            ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
