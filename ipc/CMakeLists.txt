# DDS participant, endpoints, QoS, real-time-safe publication (ARCHITECTURE.md section 4). The
# only library that compiles the generated types (needlesteer_idl is an INTERFACE target whose .c
# would be compiled again in every target linking it).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/config/dds/loopback.xml)
file(READ ${PROJECT_SOURCE_DIR}/config/dds/loopback.xml NEEDLESTEER_LOOPBACK_DDS)
configure_file(loopback_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/loopback_config.cpp @ONLY)

needlesteer_library(needlesteer_ipc
  SOURCES dds_error.cpp dds_security.cpp participant.cpp topics.cpp state.cpp sample_checks.cpp
          stamp.cpp measurement_samples.cpp dds_settings.cpp publication_monitor.cpp
          interface_filter.cpp ros2_topics.cpp ros2_samples.cpp ros2_diagnostics.cpp ros2_node_info.cpp
          ros2_transforms.cpp ros2_view.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/loopback_config.cpp ${PROJECT_BINARY_DIR}/idl/needlesteer_msgs.c
          ${NEEDLESTEER_ROS2_TYPE_SOURCES}
  PUBLIC CycloneDDS::ddsc needlesteer_robot needlesteer_sim needlesteer_inverse needlesteer_config
  PRIVATE OpenSSL::Crypto)
# The generated types: their .c compiled here (not through needlesteer_idl, an INTERFACE target
# that an installed package could not carry), their header part of ipc's interface (ipc/topics.hpp
# includes it), installed beside ipc's. A system folder: idlc's code is not ours to warn about or
# lint (its C names join ROS 2's dds_ module and trailing underscore with double underscores).
add_dependencies(needlesteer_ipc needlesteer_idl_generate needlesteer_ros2_idl_generate)
target_include_directories(needlesteer_ipc SYSTEM PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/idl>
                                                         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/idl/ros2>)
# idlc's header, installed as `installed` under the include folder, without the paths of the files
# it was made from here (it names them); `source` is its IDL, relative to the source tree.
function(install_idl_header built source installed)
  install(CODE "
    file(READ \"${built}\" header)
    string(REGEX REPLACE \"  File name: [^\\n]*\\n  Source: [^\\n]*\\n\" \"  Source: ${source}\\n\"
           header \"\${header}\")
    set(target \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${NEEDLESTEER_INSTALL_INCLUDEDIR}/${installed}\")
    message(STATUS \"Installing: \${target}\")
    file(WRITE \"\${target}\" \"\${header}\")
  " COMPONENT Development)
endfunction()
install_idl_header(${PROJECT_BINARY_DIR}/idl/needlesteer_msgs.h idl/needlesteer_msgs.idl
                   needlesteer_msgs.h)
# The ROS 2 time stamp needlesteer_msgs.h includes, where its #include names it.
install_idl_header(${PROJECT_BINARY_DIR}/idl/ros2/builtin_interfaces/msg/Time_.h
                   idl/ros2/builtin_interfaces/msg/Time_.idl builtin_interfaces/msg/Time_.h)
