needlesteer_library(needlesteer_sim
  SOURCES scenario_models.cpp equilibrium.cpp
  PUBLIC needlesteer_config needlesteer_gel needlesteer_needle needlesteer_mesh)
