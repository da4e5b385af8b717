# What `cmake --install` puts in place (docs/building.md "Installing"): the libraries, their
# headers and the CMake package needlesteer (needlesteer::<library> targets), the programs and
# their manual pages (cmake/ManPages.cmake), the systemd units and DDS configurations (systemd/),
# the scenarios, the IDL and the ROS 2 interface package, the documentation; and `make package`: Debian packages of them (CPack), needlesteer (the programs, the
# units, the configuration) and needlesteer-dev (libraries, headers, CMake package).
include(CMakePackageConfigHelpers)
set(NEEDLESTEER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/needlesteer)
set(NEEDLESTEER_DATA_DIR ${CMAKE_INSTALL_DATADIR}/needlesteer)

install(EXPORT needlesteerTargets NAMESPACE needlesteer:: DESTINATION ${NEEDLESTEER_CMAKE_DIR}
        COMPONENT Development)
configure_package_config_file(cmake/needlesteerConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/needlesteerConfig.cmake
                              INSTALL_DESTINATION ${NEEDLESTEER_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/needlesteerConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/needlesteerConfig.cmake
              ${PROJECT_BINARY_DIR}/needlesteerConfigVersion.cmake cmake/FindCHOLMOD.cmake
        DESTINATION ${NEEDLESTEER_CMAKE_DIR} COMPONENT Development)

install(DIRECTORY config/scenarios/ DESTINATION ${NEEDLESTEER_DATA_DIR}/scenarios
        COMPONENT Runtime FILES_MATCHING PATTERN "*.toml")
install(FILES idl/needlesteer_msgs.idl DESTINATION ${NEEDLESTEER_DATA_DIR}/idl COMPONENT Runtime)
# The ROS 2 package as the build wrote it from the IDL (idl/CMakeLists.txt).
install(FILES ros2/needlesteer_msgs/package.xml ros2/needlesteer_msgs/CMakeLists.txt
        DESTINATION ${NEEDLESTEER_DATA_DIR}/ros2/needlesteer_msgs COMPONENT Runtime)
install(DIRECTORY ${PROJECT_BINARY_DIR}/ros2/needlesteer_msgs/msg
        DESTINATION ${NEEDLESTEER_DATA_DIR}/ros2/needlesteer_msgs COMPONENT Runtime)

# The user's documentation next to the programs (the unit's Documentation= names DAEMON.md, the
# manual pages all of it).
set(user_docs DAEMON.md SAFETY.md SECURITY.md configuration.md PYTHON.md)
list(TRANSFORM user_docs PREPEND docs/ OUTPUT_VARIABLE user_doc_files)
install(FILES ${user_doc_files} DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)
include(ManPages)

# make package: one .deb per component, installing under /usr (the units name /usr/bin/...).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME needlesteer)
set(CPACK_PACKAGE_VENDOR needlesteer)
set(CPACK_PACKAGE_CONTACT "needlesteer <needlesteer@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_SET_DESTDIR ON)  # install(CODE) in systemd/ writes the units under DESTDIR
set(CPACK_INSTALL_PREFIX /usr)  # whatever the build's own install prefix
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL Runtime Development)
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
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "real-time inverse-FE controller for robotic needle insertion: needlesteerd (a DDS service \
under systemd), needlectl and needlesteer")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "needlesteer's libraries, headers and CMake package (find_package(needlesteer))")
include(CPack)
