needlesteer_library(needlesteer_sim
  SOURCES insertion_parameters.cpp equilibrium.cpp insertion_model.cpp insertion_step.cpp
          gel_tangent.cpp gel_linearization.cpp gel_row_columns.cpp fault_text.cpp
  PUBLIC needlesteer_gel needlesteer_needle needlesteer_mesh
         needlesteer_constraint needlesteer_robot)
