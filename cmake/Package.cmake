# make package (CPack): the Debian packages of what cmake/Install.cmake installs, under /usr
# (docs/building.md "Debian packages"): needlesteer (the programs, their manual pages, the units,
# the configuration, the Python module, the documentation), needlesteer-dev (libraries, headers,
# CMake package) and needlesteer-dbgsym (the programs' symbols).

# Each package's share/doc/<package>/ has the copyright (DEP-5) and the changelog of
# packaging/debian/, gzipped (Debian policy 12.5 and 12.7; a package whose version has no Debian
# revision is native: changelog.gz). gzip -9n: no name or time stamp, the same bytes every time.
set(debian_changelog ${PROJECT_SOURCE_DIR}/packaging/debian/changelog)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${debian_changelog})
file(STRINGS ${debian_changelog} changelog_entry LIMIT_COUNT 1)
string(REGEX MATCH "^needlesteer \\(([^)]+)\\)" changelog_entry "${changelog_entry}")
if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "${debian_changelog}: the latest entry is version '${CMAKE_MATCH_1}', the "
                      "project's is ${PROJECT_VERSION}: add the entry of ${PROJECT_VERSION}")
endif()
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/packaging)
execute_process(COMMAND gzip -9n -c ${debian_changelog}
                OUTPUT_FILE ${PROJECT_BINARY_DIR}/packaging/changelog.gz COMMAND_ERROR_IS_FATAL ANY)
set(debian_docs packaging/debian/copyright ${PROJECT_BINARY_DIR}/packaging/changelog.gz)
install(FILES ${debian_docs} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/needlesteer
        COMPONENT Runtime)
install(FILES ${debian_docs} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/needlesteer-dev
        COMPONENT Development)
# needlesteer-dbgsym is only a package (its symbols: cmake/SplitDebugSymbols.cmake).
install(FILES ${debian_docs} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/needlesteer-dbgsym
        COMPONENT DebugSymbols EXCLUDE_FROM_ALL)

# Who maintains the packages (Maintainer:; ros2/needlesteer_msgs/package.xml names the same).
set(NEEDLESTEER_MAINTAINER
    "Needlesteer maintainers <maintainers@users.noreply.needlesteer.example>"
    CACHE STRING "The Debian packages' maintainer, \"Name <email>\"")

# One .deb per component, installing under /usr (the units name /usr/bin/...).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME needlesteer)
set(CPACK_PACKAGE_VENDOR needlesteer)
set(CPACK_PACKAGE_CONTACT "${NEEDLESTEER_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${NEEDLESTEER_MAINTAINER}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)  # Apache-2.0
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_SET_DESTDIR ON)  # install(CODE) in systemd/ writes the units under DESTDIR
set(CPACK_INSTALL_PREFIX /usr)  # whatever the build's own install prefix
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL Runtime Development DebugSymbols)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME needlesteer)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)  # dpkg-shlibdeps: the libraries the programs link
# Shared memory; a fast BLAS; the Python module's interpreter and arrays.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "iceoryx, libopenblas0-pthread, python3, python3-numpy")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME needlesteer-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "needlesteer (= ${PROJECT_VERSION}), libeigen3-dev, libsuitesparse-dev, cyclonedds-dev, \
libspdlog-dev, libtomlplusplus-dev, nlohmann-json3-dev, libcli11-dev, libssl-dev, libsystemd-dev, \
pkg-config")
# The programs and the Python module stripped, their symbols and line tables in needlesteer-dbgsym;
# the static libraries without debugging information (cmake/SplitDebugSymbols.cmake). Not CPack's
# own CPACK_DEBIAN_DEBUGINFO_PACKAGE: with CMake 3.25 its package has no share/doc and md5sums
# naming the staging directory, which lintian refuses.
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/SplitDebugSymbols.cmake)
set(CPACK_NEEDLESTEER_STRIPPED_COMPONENTS Runtime Development)
set(CPACK_NEEDLESTEER_DEBUG_COMPONENT DebugSymbols)
set(CPACK_DEBIAN_DEBUGSYMBOLS_PACKAGE_NAME needlesteer-dbgsym)
set(CPACK_DEBIAN_DEBUGSYMBOLS_PACKAGE_SECTION debug)
set(CPACK_DEBIAN_DEBUGSYMBOLS_PACKAGE_DEPENDS "needlesteer (= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_DEBUGSYMBOLS_DESCRIPTION "debug symbols for needlesteer
The symbols and line tables of needlesteerd, needlectl, needlesteer and the
Python module, by build ID under /usr/lib/debug/.build-id, where gdb and
other debuggers find them for backtraces of the stripped programs.")
# The synopsis, then the long description in lines of at most 80 characters (Debian policy 3.4).
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "real-time inverse-FE controller for robotic needle insertion
Every 25 ms an inverse finite-element step over robot, needle and soft tissue
commands the joints that keep the bending needle's tip on its path.
.
needlesteerd runs it as a 40 Hz DDS (and ROS 2) service under systemd;
needlectl drives and watches it; needlesteer runs insertions, sweeps and
benchmarks offline; the Python module needlesteer runs them from Python.")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION "needlesteer's libraries, headers and CMake package
The static libraries of the needle-insertion controller (mesh, FE model,
inverse solver, robot, DDS interface), their headers and the CMake package
needlesteer: find_package(needlesteer) and the needlesteer::<library> targets.")
include(CPack)
