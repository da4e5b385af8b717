needlesteer_library(needlesteer_constraint
  SOURCES nlcp_solver.cpp compliance.cpp constraint_rows.cpp base_constraint.cpp tip_contact.cpp
          sliding_anchor.cpp registration_rows.cpp
  PUBLIC needlesteer_solve needlesteer_needle needlesteer_mesh Eigen3::Eigen
  PRIVATE needlesteer_robot)
