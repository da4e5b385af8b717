add_library(needlesteer_robot
  dh_link.cpp
  joint_limits.cpp
  serial_chain.cpp
  inverse_kinematics.cpp
  rotation.cpp)
target_include_directories(needlesteer_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(needlesteer_robot PUBLIC Eigen3::Eigen)
needlesteer_target_defaults(needlesteer_robot)
