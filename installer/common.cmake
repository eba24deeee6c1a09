# Settings shared by every CPack generator.
set(CPACK_PACKAGE_NAME "exostudio")
set(CPACK_PACKAGE_VENDOR "Exo Studio")
set(CPACK_PACKAGE_CONTACT "Exo Studio developers <dev@exostudio.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
