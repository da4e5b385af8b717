add_library(needlesteer_mesh
  tet_mesh.cpp
  box_mesh.cpp
  mesh_quality.cpp
  boundary.cpp
  uniform_grid.cpp
  spatial_queries.cpp
  gmsh_reader.cpp)
target_include_directories(needlesteer_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(needlesteer_mesh PUBLIC Eigen3::Eigen)
needlesteer_target_defaults(needlesteer_mesh)
