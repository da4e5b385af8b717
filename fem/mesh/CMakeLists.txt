needlesteer_library(needlesteer_mesh
  SOURCES tet_mesh.cpp box_mesh.cpp mesh_quality.cpp boundary.cpp uniform_grid.cpp
          spatial_queries.cpp gmsh_tokens.cpp gmsh_reader.cpp feature_edges.cpp
  PUBLIC Eigen3::Eigen)
