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
          interface_filter.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/loopback_config.cpp
  PUBLIC CycloneDDS::ddsc needlesteer_robot needlesteer_sim needlesteer_inverse needlesteer_config
  PRIVATE needlesteer_idl OpenSSL::Crypto)
# The generated header is part of ipc's interface (ipc/topics.hpp includes it).
target_include_directories(needlesteer_ipc PUBLIC ${PROJECT_BINARY_DIR}/idl)
