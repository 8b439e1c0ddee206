# Translations of the user interface, included by ui/CMakeLists.txt once hexamill_ui exists.
#
# lupdate reads the ui library's and the app's sources; the Qt Linguist sources live here in
# translations/, and the build compiles them (lrelease) into .qm files embedded in hexamill_ui's
# resources under :/i18n, where ui/application.cpp loads them. core/ has no user-facing
# translation (its diagnostics and the command line stay English).
#
#   cmake --build <build> --target update_translations    # lupdate: code strings -> .ts
#   (translate the new entries in Qt Linguist: linguist translations/hexamill_de.ts, with the
#   words of docs/glossary.md: one word per concept in each language)
#   cmake --build <build> --target release_translations   # lrelease only (the build does it too)
#   ctest --test-dir <build> -L i18n                       # complete, current, consistent?

set(HEXAMILL_TS_FILES
    "${PROJECT_SOURCE_DIR}/translations/hexamill_de.ts"
    "${PROJECT_SOURCE_DIR}/translations/hexamill_id.ts")
# English is the source language; its file holds only the plural forms ("1 error", "2 errors").
set(HEXAMILL_TS_PLURALS_FILE "${PROJECT_SOURCE_DIR}/translations/hexamill_en.ts")

# Every C++ source of the ui library (all of ui/, the 3D view included) and the app's main.cpp.
get_target_property(_hexamill_ui_sources hexamill_ui SOURCES)
set(HEXAMILL_I18N_SOURCES "")
foreach(_source IN LISTS _hexamill_ui_sources)
    if(_source MATCHES "\\.(cpp|h)$")
        cmake_path(ABSOLUTE_PATH _source BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
                   OUTPUT_VARIABLE _absolute)
        list(APPEND HEXAMILL_I18N_SOURCES "${_absolute}")
    endif()
endforeach()
list(APPEND HEXAMILL_I18N_SOURCES "${PROJECT_SOURCE_DIR}/app/main.cpp")
# lupdate resolves classes and namespaces through the includes ("ui/...", "gcode/...").
set(HEXAMILL_I18N_INCLUDES "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/core")
# Relative locations keep the .ts diffs small; entries whose string left the code are dropped.
set(HEXAMILL_LUPDATE_OPTIONS -locations relative -no-obsolete)

# hexamill_ui_lupdate, hexamill_ui_lrelease, update_translations, release_translations; the
# .qm files go into the library's resources (static library: linked into every consumer).
qt_add_translations(hexamill_ui
    TS_FILES ${HEXAMILL_TS_FILES}
    SOURCES ${HEXAMILL_I18N_SOURCES}
    INCLUDE_DIRECTORIES ${HEXAMILL_I18N_INCLUDES}
    LUPDATE_OPTIONS ${HEXAMILL_LUPDATE_OPTIONS}
    RESOURCE_PREFIX /i18n)

# The English plural forms: same sources, lupdate -pluralonly, same resource prefix. (The
# custom target only names hexamill_ui_plurals_lupdate and _lrelease.)
add_custom_target(hexamill_ui_plurals)
qt_add_lupdate(hexamill_ui_plurals
    TS_FILES ${HEXAMILL_TS_PLURALS_FILE}
    SOURCES ${HEXAMILL_I18N_SOURCES}
    INCLUDE_DIRECTORIES ${HEXAMILL_I18N_INCLUDES}
    OPTIONS -pluralonly ${HEXAMILL_LUPDATE_OPTIONS})
qt_add_lrelease(hexamill_ui_plurals
    TS_FILES ${HEXAMILL_TS_PLURALS_FILE}
    QM_FILES_OUTPUT_VARIABLE _hexamill_plurals_qm
    NO_TARGET_DEPENDENCY)
qt_add_resources(hexamill_ui hexamill_ui_plurals
    PREFIX /i18n
    BASE "${CMAKE_CURRENT_BINARY_DIR}"
    FILES ${_hexamill_plurals_qm})

# Qt's own strings (standard buttons, file dialogs) for the languages Qt has no qtbase_<lang>.qm
# for: hand-written in Qt's contexts (QPlatformTheme, QFileDialog, ...), so lupdate never touches
# them; compiled here and embedded as :/i18n/hexamill_qt_<lang>.qm, which installTranslations()
# puts in front of qtbase (ui/application.cpp).
set(HEXAMILL_QT_SUPPLEMENT_TS_FILES "${PROJECT_SOURCE_DIR}/translations/hexamill_qt_id.ts")
add_custom_target(hexamill_ui_qt_strings)
qt_add_lrelease(hexamill_ui_qt_strings
    TS_FILES ${HEXAMILL_QT_SUPPLEMENT_TS_FILES}
    QM_FILES_OUTPUT_VARIABLE _hexamill_qt_strings_qm
    NO_TARGET_DEPENDENCY)
qt_add_resources(hexamill_ui hexamill_ui_qt_strings
    PREFIX /i18n
    BASE "${CMAKE_CURRENT_BINARY_DIR}"
    FILES ${_hexamill_qt_strings_qm})

# The interface languages besides English, for packaging/ (the AppImage bundles Qt's
# qtbase_<lang>.qm for each of them where Qt has one).
set(HEXAMILL_UI_LANGUAGES "")
foreach(_ts IN LISTS HEXAMILL_TS_FILES)
    cmake_path(GET _ts STEM _stem)
    string(REGEX REPLACE "^hexamill_" "" _language "${_stem}")
    list(APPEND HEXAMILL_UI_LANGUAGES "${_language}")
endforeach()
set(HEXAMILL_UI_LANGUAGES "${HEXAMILL_UI_LANGUAGES}" CACHE INTERNAL "Interface languages (not en)")

# What tests/ui/translations.cmake's completeness check needs: lupdate, the sources, the files.
set(_hexamill_i18n_json_sources "")
foreach(_source IN LISTS HEXAMILL_I18N_SOURCES)
    string(APPEND _hexamill_i18n_json_sources "\n    \"${_source}\",")
endforeach()
string(REGEX REPLACE ",$" "" _hexamill_i18n_json_sources "${_hexamill_i18n_json_sources}")
list(TRANSFORM HEXAMILL_I18N_INCLUDES PREPEND "\"" OUTPUT_VARIABLE _hexamill_i18n_json_includes)
list(TRANSFORM _hexamill_i18n_json_includes APPEND "\"")
list(JOIN _hexamill_i18n_json_includes ", " _hexamill_i18n_json_includes)
list(TRANSFORM HEXAMILL_TS_FILES PREPEND "\"" OUTPUT_VARIABLE _hexamill_i18n_json_ts)
list(TRANSFORM _hexamill_i18n_json_ts APPEND "\"")
list(JOIN _hexamill_i18n_json_ts ", " _hexamill_i18n_json_ts)
set(HEXAMILL_I18N_CHECK_CONFIG "${PROJECT_BINARY_DIR}/translations/check_translations.json"
    CACHE INTERNAL "Configuration of the translation completeness check")
file(GENERATE OUTPUT "${HEXAMILL_I18N_CHECK_CONFIG}" CONTENT "{
  \"lupdate\": \"$<TARGET_FILE:${QT_CMAKE_EXPORT_NAMESPACE}::lupdate>\",
  \"includes\": [${_hexamill_i18n_json_includes}],
  \"sources\": [${_hexamill_i18n_json_sources}
  ],
  \"ts\": [${_hexamill_i18n_json_ts}],
  \"plurals_ts\": [\"${HEXAMILL_TS_PLURALS_FILE}\"]
}
")
