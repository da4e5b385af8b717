# The systemd units (docs/DAEMON.md), written at install time with the prefix installed to
# (`cmake --install build --prefix P` names P/bin/needlesteerd and the documentation in
# P/share/doc/needlesteer, cmake/Install.cmake), and the DDS and RouDi configurations they name.
include(GNUInstallDirs)
find_program(IOX_ROUDI iox-roudi PATHS /usr/bin REQUIRED)
install(CODE "
  set(NEEDLESTEER_BIN_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(NEEDLESTEER_DATA_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/needlesteer\")
  set(NEEDLESTEER_DOC_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
  set(IOX_ROUDI \"${IOX_ROUDI}\")
  foreach(unit needlesteerd.service iox-roudi.service)
    set(target \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/\${unit}\")
    message(STATUS \"Installing: \${target}\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/\${unit}.in\" \"\${target}\" @ONLY)
  endforeach()
" COMPONENT Runtime)
install(FILES ${PROJECT_SOURCE_DIR}/config/dds/loopback.xml
              ${PROJECT_SOURCE_DIR}/config/dds/shared_memory.xml
              ${PROJECT_SOURCE_DIR}/config/dds/ros2.xml
              ${PROJECT_SOURCE_DIR}/config/dds/roudi.toml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/needlesteer/dds COMPONENT Runtime)
