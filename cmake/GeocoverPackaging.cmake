# Desktop integration and the Debian package (`cpack -G DEB` in a built tree; packaging/package.sh
# builds and checks it). The programs and plugins install themselves (app/cli, app/gui,
# geocover_add_plugin); this adds the desktop entry, icons, AppStream metainfo, the project MIME
# type and the CLI's man page, then configures CPack. Included last, so every target exists.

set(GEOCOVER_APP_ID "io.geocover.GeoCover")
# The date of the release named by PROJECT_VERSION, for the AppStream metainfo.
set(GEOCOVER_RELEASE_DATE "2026-12-14")
set(GEOCOVER_PACKAGE_MAINTAINER "GeoCover developers" CACHE STRING
    "Maintainer field of the Debian package (\"Name <address>\")")

# The desktop entry, AppStream, MIME type and icons live in resources/ (the programs load the
# icons from there too); only the man page, which is documentation, is in packaging/deb.
set(_geocover_resources_dir "${PROJECT_SOURCE_DIR}/resources")
set(_geocover_deb_dir "${PROJECT_SOURCE_DIR}/packaging/deb")
set(_geocover_gen_dir "${PROJECT_BINARY_DIR}/packaging")

install(FILES "${_geocover_resources_dir}/${GEOCOVER_APP_ID}.desktop"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")

configure_file("${_geocover_resources_dir}/${GEOCOVER_APP_ID}.metainfo.xml.in"
               "${_geocover_gen_dir}/${GEOCOVER_APP_ID}.metainfo.xml" @ONLY)
install(FILES "${_geocover_gen_dir}/${GEOCOVER_APP_ID}.metainfo.xml"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")

install(FILES "${_geocover_resources_dir}/${GEOCOVER_APP_ID}.mime.xml"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages" RENAME "${GEOCOVER_APP_ID}.xml")

# The PNGs are renders of the SVG, committed (resources/icons/render.sh makes them).
foreach(size 16 22 24 32 48 64 128 256)
    install(FILES "${_geocover_resources_dir}/icons/${GEOCOVER_APP_ID}-${size}.png"
            DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps"
            RENAME "${GEOCOVER_APP_ID}.png")
endforeach()
install(FILES "${_geocover_resources_dir}/icons/${GEOCOVER_APP_ID}.svg"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")

# Compressed at configure time by CMake itself (a raw gzip stream), so no gzip program is needed;
# configure_file makes an edit of the page re-run the configure step.
configure_file("${_geocover_deb_dir}/geocover-cli.1.in" "${_geocover_gen_dir}/geocover-cli.1"
               @ONLY)
file(ARCHIVE_CREATE OUTPUT "${_geocover_gen_dir}/geocover-cli.1.gz"
     PATHS "${_geocover_gen_dir}/geocover-cli.1" FORMAT raw COMPRESSION GZip COMPRESSION_LEVEL 9
     MTIME "1970-01-01 00:00:00 UTC")
install(FILES "${_geocover_gen_dir}/geocover-cli.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")

set(CPACK_PACKAGE_NAME "geocover")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "GeoCover")
set(CPACK_PACKAGE_CONTACT "${GEOCOVER_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# The long description as Debian wants it: lines under 80 columns, a lone "." between paragraphs.
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "GeoCover plans camera viewpoints for non-destructive inspection (active\n"
    "thermography, laser shearography) of curved panels. It propagates a grid of\n"
    "viewpoints over an imported panel (STL, OBJ, PLY, STEP, IGES) along straightest\n"
    "geodesics, measures the coverage, links the viewpoints into a travel path and\n"
    "exports KUKA KRL, ABB RAPID or G-code programs.\n"
    ".\n"
    "This package holds the Qt workstation geocover, the command line geocover-cli\n"
    "and the importer, criterion, travel planner and post-processor plugins.")
# RelWithDebInfo binaries: the package ships them stripped.
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${GEOCOVER_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# dpkg-shlibdeps finds the linked libraries (Qt, Qt 3D, assimp, Embree, OCCT, TBB...); these are
# loaded at run time and invisible to it: Qt's platform plugins beyond xcb, Qt 3D's renderer
# plugins (libopenglrenderer.so, in libqt63drender6) and the libQt6OpenGL they need, and Mesa's
# drivers. (A font comes through libqt6gui6 -> libfontconfig1 -> fontconfig-config.)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libfcl0.7 (core/motion's collision checks) is linked and found by dpkg-shlibdeps too; it is
# named so the dependency stays if the CLI ever loads it another way.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "qt6-qpa-plugins, libqt63drender6, libqt6opengl6, libgl1-mesa-dri, libfcl0.7")
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)

include(CPack)
