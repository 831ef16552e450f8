# Installation and the Debian package (issue 6): `cmake --install` puts the
# binaries (each lamina_add_executable installs itself), the systemd units,
# the udev rule, the sysusers/tmpfiles snippets, the default configuration
# (/etc/lamina/lamina.json) and the printer/material profiles
# (share/lamina); `cpack -G DEB` builds a .deb from the same rules.
include(GNUInstallDirs)

set(LAMINA_SYSTEMD_UNIT_DIR "lib/systemd/system" CACHE STRING "Where the systemd units are installed (below the prefix)")
set(LAMINA_UDEV_RULES_DIR "lib/udev/rules.d" CACHE STRING "Where the udev rule is installed (below the prefix)")

install(FILES systemd/lamina.service systemd/lamina.socket DESTINATION ${LAMINA_SYSTEMD_UNIT_DIR})
install(FILES systemd/70-lamina-printers.rules DESTINATION ${LAMINA_UDEV_RULES_DIR})
install(FILES systemd/lamina.sysusers DESTINATION lib/sysusers.d RENAME lamina.conf)
install(FILES systemd/lamina.tmpfiles DESTINATION lib/tmpfiles.d RENAME lamina.conf)
# laminad reads /etc/lamina/lamina.json when installed: the default prefix
# (/usr/local) and the Debian package (/usr) both put it there.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr/local" OR CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(lamina_config_dir /etc/lamina)
else()
  set(lamina_config_dir ${CMAKE_INSTALL_FULL_SYSCONFDIR}/lamina)
endif()
install(FILES config/lamina.json DESTINATION ${lamina_config_dir})
foreach(folder printers materials schema)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/config/${folder})
    install(DIRECTORY config/${folder} DESTINATION ${CMAKE_INSTALL_DATADIR}/lamina)
  endif()
endforeach()
if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/examples/models)
  install(DIRECTORY examples/models DESTINATION ${CMAKE_INSTALL_DATADIR}/lamina/examples)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/README.md)
  install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

set(CPACK_PACKAGE_NAME "lamina")
set(CPACK_PACKAGE_VENDOR "Lamina")
set(CPACK_PACKAGE_CONTACT "Lamina maintainers <lamina@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Printer-side slicing service: slices NURBS solids just ahead of a Marlin printer")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "misc")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "systemd")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    "${CMAKE_CURRENT_SOURCE_DIR}/systemd/debian/postinst;${CMAKE_CURRENT_SOURCE_DIR}/systemd/debian/prerm;${CMAKE_CURRENT_SOURCE_DIR}/systemd/debian/conffiles")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
include(CPack)
