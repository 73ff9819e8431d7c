# CPack: `cpack -G DEB` in the build folder makes a .deb of what `cmake --install` puts in place.
# The binaries go in stripped: a RelWithDebInfo build's debug info would make the package about
# 65 MB for nothing a user runs. dpkg-shlibdeps needs `file` (in scripts/debian-packages.txt).
set(CPACK_PACKAGE_NAME "ballcloth")
set(CPACK_PACKAGE_VENDOR "ballcloth developers")
set(CPACK_PACKAGE_CONTACT "ballcloth developers <ballcloth@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_STRIP_FILES ON)
include(CPack)
