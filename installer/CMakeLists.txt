# Installer: desktop integration, assets, and CPack. `cpack -G DEB` in the build directory
# makes the Debian package (see installer/deb.cmake).
include(GNUInstallDirs)
install(FILES linux/exostudio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES linux/exostudio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME exostudio.xml)
install(FILES ${PROJECT_SOURCE_DIR}/assets/icons/exostudio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# Presets, schema and other data the programs read at run time (core/common asset lookup:
# <prefix>/share/exostudio).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/exostudio
        PATTERN "icons" EXCLUDE)

include(${CMAKE_CURRENT_SOURCE_DIR}/common.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/deb.cmake)
include(CPack)
