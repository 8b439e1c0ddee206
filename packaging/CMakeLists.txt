# Distribution: desktop integration files, install rules, the DEB (CPack) and the AppImage.
#
#   cmake --build <build> --target appimage       -> <build>/HexaMill-<arch>.AppImage
#   cpack --config <build>/CPackConfig.cmake -G DEB -> hexamill_<version>_<arch>.deb
#
# Tests (label "packaging"): packaging.desktop_files, packaging.deb, packaging.appimage (with
# packaging.appimage_build as its fixture setup).

set(HEXAMILL_RESOURCES_DIR "${PROJECT_SOURCE_DIR}/resources")
set(HEXAMILL_ICON_SVG "${HEXAMILL_RESOURCES_DIR}/icons/hexamill.svg")
set(HEXAMILL_ICON_SIZES 16 24 32 48 64 128 256)
set(HEXAMILL_ICON_DIR "${CMAKE_CURRENT_BINARY_DIR}/icons/hicolor")

# ---- PNG icons, rendered from the SVG at build time --------------------------------------------
find_program(HEXAMILL_RSVG_CONVERT rsvg-convert)
set(_icon_pngs "")
if(HEXAMILL_RSVG_CONVERT)
    foreach(size IN LISTS HEXAMILL_ICON_SIZES)
        set(_dir "${HEXAMILL_ICON_DIR}/${size}x${size}/apps")
        add_custom_command(OUTPUT "${_dir}/hexamill.png"
            COMMAND ${CMAKE_COMMAND} -E make_directory "${_dir}"
            COMMAND ${HEXAMILL_RSVG_CONVERT} -w ${size} -h ${size} -o "${_dir}/hexamill.png"
                    "${HEXAMILL_ICON_SVG}"
            DEPENDS "${HEXAMILL_ICON_SVG}"
            COMMENT "Rendering the ${size}x${size} icon"
            VERBATIM)
        list(APPEND _icon_pngs "${_dir}/hexamill.png")
    endforeach()
    add_custom_target(hexamill_icons ALL DEPENDS ${_icon_pngs})
else()
    message(STATUS "rsvg-convert not found (librsvg2-bin): no PNG icons, no AppImage; "
                   "the DEB gets the SVG icon only")
endif()

# ---- man page, compressed as Debian wants it -----------------------------------------------------
set(_man_gz "${CMAKE_CURRENT_BINARY_DIR}/hexamill.1.gz")
find_program(HEXAMILL_GZIP gzip)
if(HEXAMILL_GZIP)
    add_custom_command(OUTPUT "${_man_gz}"
        COMMAND ${CMAKE_COMMAND} -E copy "${PROJECT_SOURCE_DIR}/docs/hexamill.1"
                "${CMAKE_CURRENT_BINARY_DIR}/hexamill.1"
        COMMAND ${HEXAMILL_GZIP} -9 -n -f "${CMAKE_CURRENT_BINARY_DIR}/hexamill.1"
        DEPENDS "${PROJECT_SOURCE_DIR}/docs/hexamill.1"
        COMMENT "Compressing the man page"
        VERBATIM)
    add_custom_target(hexamill_manpage ALL DEPENDS "${_man_gz}")
endif()

# ---- Debian copyright file (machine-readable format) --------------------------------------------
file(READ "${PROJECT_SOURCE_DIR}/LICENSE" _license)
string(REGEX REPLACE "\n\n" "\n.\n" _license_body "${_license}")
string(REGEX REPLACE "\n" "\n " _license_body "${_license_body}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/copyright"
    "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"
    "Upstream-Name: HexaMill\n"
    "Source: ${PROJECT_HOMEPAGE_URL}\n\n"
    "Files: *\n"
    "Copyright: 2026 HexaMill developers\n"
    "License: MIT\n ${_license_body}\n")

# ---- install rules (the binary itself: app/CMakeLists.txt) ----------------------------------------
# The installed binary finds its libraries in the system folders. qt_standard_project_setup()
# gives it an $ORIGIN:$ORIGIN/../lib RUNPATH, which a distribution package must not carry
# (lintian: custom-library-search-path). The AppImage sets its own RUNPATHs with patchelf.
if(TARGET hexamill)
    set_property(TARGET hexamill PROPERTY INSTALL_RPATH "")
endif()
set(_datadir "${CMAKE_INSTALL_DATADIR}")
foreach(_sub machines examples)
    if(IS_DIRECTORY "${HEXAMILL_RESOURCES_DIR}/${_sub}")
        install(DIRECTORY "${HEXAMILL_RESOURCES_DIR}/${_sub}/"
                DESTINATION "${_datadir}/hexamill/${_sub}")
    endif()
endforeach()
install(FILES "${HEXAMILL_RESOURCES_DIR}/hexamill.desktop"
        DESTINATION "${_datadir}/applications")
install(FILES "${HEXAMILL_RESOURCES_DIR}/io.github.hexamill.HexaMill.metainfo.xml"
        DESTINATION "${_datadir}/metainfo")
install(FILES "${HEXAMILL_RESOURCES_DIR}/mime/hexamill-gcode.xml"
        DESTINATION "${_datadir}/mime/packages")
install(FILES "${HEXAMILL_ICON_SVG}" DESTINATION "${_datadir}/icons/hicolor/scalable/apps")
if(HEXAMILL_RSVG_CONVERT)
    foreach(size IN LISTS HEXAMILL_ICON_SIZES)
        install(FILES "${HEXAMILL_ICON_DIR}/${size}x${size}/apps/hexamill.png"
                DESTINATION "${_datadir}/icons/hicolor/${size}x${size}/apps")
    endforeach()
endif()
if(HEXAMILL_GZIP)
    install(FILES "${_man_gz}" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
else()
    install(FILES "${PROJECT_SOURCE_DIR}/docs/hexamill.1" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
endif()
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/copyright" DESTINATION "${_datadir}/doc/hexamill")

# ---- DEB via CPack ------------------------------------------------------------------------------
set(HEXAMILL_PACKAGE_CONTACT "HexaMill developers <hexamill@users.noreply.github.com>"
    CACHE STRING "Maintainer of the DEB package (Name <email>)")
set(CPACK_PACKAGE_NAME hexamill)
set(CPACK_PACKAGE_VENDOR "HexaMill developers")
set(CPACK_PACKAGE_CONTACT "${HEXAMILL_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Long description, wrapped for dpkg (each line becomes one line of the Description field).
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
    "HexaMill is the operator application for a five-axis milling machine whose"
    "spindle is carried by a Stewart platform: a hexapod of six DC-motor ball-screw"
    "actuators. It reads RS-274/NGC G-code, validates programs against the reachable"
    "workspace and the actuator limits, shows the tool path, the workspace and the"
    "platform in 3D, and simulates the machine with its cascade position and speed"
    "control."
    "."
    "The same binary offers headless commands (ik, fk, validate, simulate,"
    "workspace) for scripts and continuous integration.")
set(CPACK_PACKAGE_HOMEPAGE_URL "${PROJECT_HOMEPAGE_URL}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_DIRECTORY "${CMAKE_BINARY_DIR}/packages")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
find_program(HEXAMILL_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(HEXAMILL_DPKG_SHLIBDEPS)
    set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
    message(STATUS "dpkg-shlibdeps not found (dpkg-dev): the DEB's Depends lists only the Qt "
                   "plugin packages")
endif()
# Loaded at run time, so dpkg-shlibdeps cannot see them: the SVG icon engine and image format,
# and Qt 3D's renderer plugins. (The xcb platform plugin is part of libqt6gui6.)
# libqt6keychain1 is linked (dpkg-shlibdeps finds it too), listed for builds without dpkg-dev.
get_property(_hexamill_keychain GLOBAL PROPERTY HEXAMILL_WITH_KEYCHAIN)
if(_hexamill_keychain)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6, libqt63drender6, libqt6keychain1")
else()
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6, libqt63drender6")
endif()
# qt6-translations-l10n: Qt's own strings (dialog buttons) in the language of the interface.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland, libgl1-mesa-dri, qt6-translations-l10n")
include(CPack)

# ---- AppImage -------------------------------------------------------------------------------------
add_subdirectory(appimage)

# ---- tests ----------------------------------------------------------------------------------------
if(HEXAMILL_BUILD_TESTS)
    find_program(HEXAMILL_DESKTOP_FILE_VALIDATE desktop-file-validate)
    find_program(HEXAMILL_APPSTREAMCLI appstreamcli)
    if(HEXAMILL_DESKTOP_FILE_VALIDATE AND HEXAMILL_APPSTREAMCLI)
        add_test(NAME packaging.desktop_files
            COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check-desktop-files.sh"
                    "${HEXAMILL_RESOURCES_DIR}")
        set_tests_properties(packaging.desktop_files PROPERTIES LABELS packaging TIMEOUT 60)
    else()
        message(STATUS "desktop-file-validate or appstreamcli missing: no packaging.desktop_files test")
    endif()

    # The DEB test checks a release-like package: the GUI build, without sanitizers.
    find_program(HEXAMILL_DPKG_DEB dpkg-deb)
    if(HEXAMILL_DPKG_DEB AND HEXAMILL_BUILD_UI AND NOT HEXAMILL_SANITIZE)
        add_test(NAME packaging.deb
            COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test-deb.sh" "${CMAKE_CPACK_COMMAND}"
                    "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" "${PROJECT_VERSION}")
        set_tests_properties(packaging.deb PROPERTIES
            LABELS packaging TIMEOUT 600 RESOURCE_LOCK hexamill_build_tree)
    endif()
endif()
