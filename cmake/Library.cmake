# needlesteer_library(<name> SOURCES <files>... [PUBLIC <targets>...] [PRIVATE <targets>...])
# One library per folder (ARCHITECTURE.md section 6): includes resolve from the repository root
# ("robot/serial_chain.hpp"), and the project's warnings apply.
function(needlesteer_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  needlesteer_target_defaults(${name})
endfunction()
