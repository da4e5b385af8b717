needlesteer_library(needlesteer_needle
  SOURCES beam_section.cpp corotational_beam.cpp rotation_jacobian.cpp beam_autodiff.cpp
          block_tridiagonal.cpp needle_model.cpp
          needle_statics.cpp
  PUBLIC Eigen3::Eigen)
# GCC 12 raises a false -Wuse-after-free inside Eigen's aligned_free when it inlines the nested
# AutoDiffScalar code of this file.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(beam_autodiff.cpp PROPERTIES COMPILE_OPTIONS -Wno-use-after-free)
endif()
