needlesteer_library(needlesteer_constraint
  SOURCES nlcp_solver.cpp
  PUBLIC Eigen3::Eigen)
