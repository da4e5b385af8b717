needlesteer_library(needlesteer_inverse
  SOURCES embedded_path.cpp objective.cpp joint_step.cpp inverse_step.cpp registration.cpp
    gel_pose.cpp
  PUBLIC needlesteer_sim needlesteer_robot)
