# Debian package. dpkg-shlibdeps finds the linked libraries; what Qt and Mesa load at run time
# (the platform plugins, the SVG icon engine, the DRI drivers, a font) it cannot see, so those
# are listed by hand. shared-mime-info and desktop-file-utils run their own dpkg triggers for
# the MIME type and the desktop entry.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "qt6-qpa-plugins, libqt6svg6, libgl1-mesa-dri, libglx-mesa0, fonts-dejavu-core, shared-mime-info")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "desktop-file-utils, hicolor-icon-theme")
