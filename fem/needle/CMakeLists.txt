add_library(needlesteer_needle beam_section.cpp corotational_beam.cpp block_tridiagonal.cpp
                               needle_model.cpp needle_statics.cpp
)
target_include_directories(needlesteer_needle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(needlesteer_needle PUBLIC Eigen3::Eigen)
needlesteer_target_defaults(needlesteer_needle)
# GCC 12 raises a false -Wuse-after-free inside Eigen's aligned_free when it inlines the nested
# AutoDiffScalar code of this file.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(corotational_beam.cpp PROPERTIES COMPILE_OPTIONS -Wno-use-after-free)
endif()
