# What `cmake --install` puts in place (docs/building.md "Installing"): the libraries, their
# headers and the CMake package needlesteer (needlesteer::<library> targets), the programs and
# their manual pages (cmake/ManPages.cmake), the systemd units and DDS configurations (systemd/),
# the scenarios, the IDL and the ROS 2 interface package, the documentation; and the Debian
# packages of them that `make package` writes (cmake/Package.cmake).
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
# RViz 2's view of the daemon on its defaults (docs/DAEMON.md "From ROS 2").
install(FILES rviz/needlesteer.rviz DESTINATION ${NEEDLESTEER_DATA_DIR}/rviz COMPONENT Runtime)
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

include(Package)
