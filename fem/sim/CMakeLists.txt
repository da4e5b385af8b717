add_library(needlesteer_sim scenario_models.cpp equilibrium.cpp)
target_include_directories(needlesteer_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(needlesteer_sim PUBLIC needlesteer_config needlesteer_gel needlesteer_needle
                                             needlesteer_mesh)
needlesteer_target_defaults(needlesteer_sim)
