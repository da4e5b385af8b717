needlesteer_library(needlesteer_robot
  SOURCES dh_link.cpp joint_limits.cpp serial_chain.cpp inverse_kinematics.cpp rotation.cpp
          joint_trajectory.cpp urdf.cpp
  PUBLIC Eigen3::Eigen)
