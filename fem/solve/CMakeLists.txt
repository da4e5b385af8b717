needlesteer_library(needlesteer_solve
  SOURCES sparse_cholesky.cpp conjugate_gradient.cpp metis_signals.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE CHOLMOD::CHOLMOD ${CMAKE_DL_LIBS})
