needlesteer_library(needlesteer_constraint
  SOURCES nlcp_solver.cpp compliance.cpp
  PUBLIC needlesteer_solve needlesteer_needle Eigen3::Eigen)
