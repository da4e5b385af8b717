needlesteer_library(needlesteer_inverse
  SOURCES embedded_path.cpp objective.cpp joint_scale.cpp joint_step.cpp inverse_step.cpp
    registration.cpp gel_pose.cpp path_shape.cpp
  PUBLIC needlesteer_sim needlesteer_robot)
