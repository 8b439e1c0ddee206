# The AppImage: HexaMill's own type-2 runtime (runtime.c) and the `appimage` target, which
# bundles hexamill with Qt (build-appimage.sh) into ${CMAKE_BINARY_DIR}/HexaMill-<arch>.AppImage.
# Neither is part of `all`: build them with `cmake --build <build> --target appimage`.

set(HEXAMILL_APPIMAGE_ARCH "${CMAKE_SYSTEM_PROCESSOR}")
set(HEXAMILL_APPIMAGE "${CMAKE_BINARY_DIR}/HexaMill-${HEXAMILL_APPIMAGE_ARCH}.AppImage")

# ---- runtime dependencies: squashfuse (reader + FUSE low-level ops), libfuse 3 and the
# decompressors squashfuse was built with, static where the archives exist, so that the
# runtime needs nothing but glibc on the host.
find_path(HEXAMILL_SQUASHFUSE_INCLUDE_DIR squashfuse/ll.h)
set(_runtime_libs "")
set(_runtime_missing "")
set(_runtime_shared "")
foreach(_lib squashfuse_ll fuse3 zstd lz4 lzo2 lzma z)
    find_library(HEXAMILL_RUNTIME_${_lib}_LIBRARY NAMES lib${_lib}.a ${_lib})
    set(_path "${HEXAMILL_RUNTIME_${_lib}_LIBRARY}")
    if(NOT _path)
        list(APPEND _runtime_missing ${_lib})
    else()
        list(APPEND _runtime_libs "${_path}")
        if(NOT _path MATCHES "\\.a$")
            list(APPEND _runtime_shared ${_lib})
        endif()
    endif()
endforeach()

find_program(HEXAMILL_MKSQUASHFS mksquashfs)
find_program(HEXAMILL_PATCHELF patchelf)
set(_tools_missing "")
foreach(_tool MKSQUASHFS PATCHELF RSVG_CONVERT)
    if(NOT HEXAMILL_${_tool})
        string(TOLOWER ${_tool} _name)
        string(REPLACE "_" "-" _name ${_name})
        list(APPEND _tools_missing ${_name})
    endif()
endforeach()

if(NOT HEXAMILL_SQUASHFUSE_INCLUDE_DIR OR _runtime_missing)
    message(STATUS "AppImage: disabled, the runtime needs libsquashfuse-dev and libfuse3-dev "
                   "(missing: ${_runtime_missing})")
    return()
endif()
if(_runtime_shared)
    message(STATUS "AppImage: no static archive of ${_runtime_shared}; the runtime links them "
                   "dynamically (static: libzstd-dev, liblz4-dev, liblzo2-dev, liblzma-dev)")
endif()

add_executable(hexamill_appimage_runtime EXCLUDE_FROM_ALL runtime.c)
set_target_properties(hexamill_appimage_runtime PROPERTIES
    OUTPUT_NAME appimage-runtime
    AUTOMOC OFF
    AUTOUIC OFF
    AUTORCC OFF
    C_STANDARD 11
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
target_compile_definitions(hexamill_appimage_runtime PRIVATE
    HEXAMILL_RUNTIME_VERSION="${PROJECT_VERSION}")
target_include_directories(hexamill_appimage_runtime SYSTEM PRIVATE
    "${HEXAMILL_SQUASHFUSE_INCLUDE_DIR}")
target_link_libraries(hexamill_appimage_runtime PRIVATE
    ${_runtime_libs} Threads::Threads ${CMAKE_DL_LIBS} hexamill::warnings)
# Stripped: it is copied into every image. Section headers stay, which the runtime reads to find
# where it ends.
target_link_options(hexamill_appimage_runtime PRIVATE $<$<NOT:$<CONFIG:Debug>>:-s>)
# The type-2 magic "AI" 2 at offset 8 (EI_PAD, ignored by the kernel), patched after linking.
add_custom_command(TARGET hexamill_appimage_runtime POST_BUILD
    COMMAND sh -c "printf 'AI\\002' | dd of=\"$1\" bs=1 seek=8 count=3 conv=notrunc status=none"
            sh "$<TARGET_FILE:hexamill_appimage_runtime>"
    COMMENT "Writing the AppImage type-2 magic into the runtime"
    VERBATIM)

if(_tools_missing)
    message(STATUS "AppImage: no `appimage` target, missing ${_tools_missing}")
    return()
endif()
if(NOT TARGET hexamill OR NOT HEXAMILL_BUILD_UI)
    message(STATUS "AppImage: no `appimage` target without the GUI (HEXAMILL_BUILD_UI=OFF)")
    return()
endif()

# Qt's plugin folder, from an imported plugin target (falls back to qtpaths).
if(TARGET Qt6::QXcbIntegrationPlugin)
    set(_qt_plugins "$<TARGET_FILE_DIR:Qt6::QXcbIntegrationPlugin>/..")
else()
    find_program(HEXAMILL_QTPATHS NAMES qtpaths6 qtpaths)
    execute_process(COMMAND ${HEXAMILL_QTPATHS} --query QT_INSTALL_PLUGINS
        OUTPUT_VARIABLE _qt_plugins OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

# Qt's translations folder (qtbase_<lang>.qm, bundled for HexaMill's languages).
find_program(HEXAMILL_QTPATHS NAMES qtpaths6 qtpaths)
set(_qt_translations "")
if(HEXAMILL_QTPATHS)
    execute_process(COMMAND ${HEXAMILL_QTPATHS} --query QT_INSTALL_TRANSLATIONS
        OUTPUT_VARIABLE _qt_translations OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(_qt_translation_files "")
foreach(_language IN LISTS HEXAMILL_UI_LANGUAGES)
    if(EXISTS "${_qt_translations}/qtbase_${_language}.qm")
        list(APPEND _qt_translation_files "${_qt_translations}/qtbase_${_language}.qm")
    endif()
endforeach()
list(JOIN HEXAMILL_UI_LANGUAGES " " _languages)

file(GLOB_RECURSE _appimage_data CONFIGURE_DEPENDS
    "${HEXAMILL_RESOURCES_DIR}/machines/*" "${HEXAMILL_RESOURCES_DIR}/examples/*")
add_custom_command(OUTPUT "${HEXAMILL_APPIMAGE}"
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/build-appimage.sh"
        --binary "$<TARGET_FILE:hexamill>"
        --runtime "$<TARGET_FILE:hexamill_appimage_runtime>"
        --source-dir "${PROJECT_SOURCE_DIR}"
        --icons-dir "${HEXAMILL_ICON_DIR}"
        --qt-plugins-dir "${_qt_plugins}"
        --appdir "${CMAKE_CURRENT_BINARY_DIR}/AppDir"
        --output "${HEXAMILL_APPIMAGE}"
        --version "${PROJECT_VERSION}"
        --qt-translations-dir "${_qt_translations}"
        --languages "${_languages}"
    DEPENDS hexamill hexamill_appimage_runtime hexamill_icons
        "${CMAKE_CURRENT_SOURCE_DIR}/build-appimage.sh"
        "${HEXAMILL_RESOURCES_DIR}/hexamill.desktop"
        "${HEXAMILL_RESOURCES_DIR}/io.github.hexamill.HexaMill.metainfo.xml"
        "${HEXAMILL_RESOURCES_DIR}/mime/hexamill-gcode.xml"
        "${HEXAMILL_ICON_SVG}" ${_icon_pngs} ${_appimage_data} ${_qt_translation_files}
    COMMENT "Building ${HEXAMILL_APPIMAGE}"
    USES_TERMINAL
    VERBATIM)
add_custom_target(appimage DEPENDS "${HEXAMILL_APPIMAGE}")

if(HEXAMILL_BUILD_TESTS AND NOT HEXAMILL_SANITIZE)
    # Setup test: (re)build the image. The check runs on the result; a fixture orders them.
    add_test(NAME packaging.appimage_build
        COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target appimage)
    set_tests_properties(packaging.appimage_build PROPERTIES
        LABELS packaging TIMEOUT 600 FIXTURES_SETUP hexamill_appimage
        RESOURCE_LOCK hexamill_build_tree)
    add_test(NAME packaging.appimage
        COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test-appimage.sh" "${HEXAMILL_APPIMAGE}")
    set_tests_properties(packaging.appimage PROPERTIES
        LABELS packaging TIMEOUT 300 FIXTURES_REQUIRED hexamill_appimage)
endif()
