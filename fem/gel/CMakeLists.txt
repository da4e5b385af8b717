needlesteer_library(needlesteer_gel
  SOURCES corotational_tet.cpp gel_model.cpp gel_statics.cpp
  PUBLIC needlesteer_mesh needlesteer_solve Eigen3::Eigen)
