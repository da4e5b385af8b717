needlesteer_library(needlesteer_sim
  SOURCES scenario_models.cpp equilibrium.cpp insertion_model.cpp insertion_step.cpp
          gel_tangent.cpp gel_linearization.cpp
          replay_trajectory.cpp
  PUBLIC needlesteer_config needlesteer_gel needlesteer_needle needlesteer_mesh
         needlesteer_constraint needlesteer_robot)
