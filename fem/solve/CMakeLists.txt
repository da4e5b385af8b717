add_library(needlesteer_solve sparse_cholesky.cpp conjugate_gradient.cpp)
target_include_directories(needlesteer_solve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(needlesteer_solve PUBLIC Eigen3::Eigen PRIVATE CHOLMOD::CHOLMOD)
needlesteer_target_defaults(needlesteer_solve)
