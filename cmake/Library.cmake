# One library per folder (ARCHITECTURE.md section 6), whose headers are seen only by the targets
# that link it: includes name the folder from the repository root ("fem/sim/insertion_step.hpp"),
# but no target sees the repository root itself. Each library gets an include root of its own in
# the build tree holding just its folder (a symbolic link), PUBLIC, so an include of a library a
# target does not link fails to build: the layering that scripts/check_layers.py checks in
# make lint is also what the build allows. Which library may link which is the layer order,
# checked at configure time (cmake/Layers.cmake) on every target made here.
include(GNUInstallDirs)
include(Layers)
set(NEEDLESTEER_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/needlesteer)

# needlesteer_folder_root(<out-var> <name> [<subfolder>]): the include root of the current source
# folder (or of its subfolder), for target <name>: <build>/include/<name>/<folder> links to it.
# The target is of that folder for the layer check too.
function(needlesteer_folder_root out name)
  set(source ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARGC GREATER 2)
    set(source ${source}/${ARGV2})
  endif()
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${source})
  needlesteer_layered_target(${name} ${folder})
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${source} ${root}/${folder} SYMBOLIC)
  endif()
  set(${out} ${root} PARENT_SCOPE)
endfunction()

# needlesteer_library(<name> [FOLDER <subfolder>] SOURCES <files>... [PUBLIC <targets>...]
#                     [PRIVATE <targets>...]): FOLDER when the library is a subfolder's alone.
# Installed (cmake/Install.cmake): the library in the export set needlesteerTargets, its folder's
# headers under include/needlesteer/<folder>/, which is its include root there.
function(needlesteer_library name)
  cmake_parse_arguments(ARG "" "FOLDER" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  needlesteer_folder_root(root ${name} ${ARG_FOLDER})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${root}>
                                            $<INSTALL_INTERFACE:${NEEDLESTEER_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  needlesteer_target_defaults(${name})
  needlesteer_install_library(${name} ${ARG_FOLDER})
endfunction()

# needlesteer_install_library(<name> [<subfolder>]): the library and the headers of its folder.
function(needlesteer_install_library name)
  set(source ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARGC GREATER 1)
    set(source ${source}/${ARGV1})
  endif()
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${source})
  file(GLOB headers ${source}/*.hpp)
  install(TARGETS ${name} EXPORT needlesteerTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          COMPONENT Development)
  install(FILES ${headers} DESTINATION ${NEEDLESTEER_INSTALL_INCLUDEDIR}/${folder}
          COMPONENT Development)
endfunction()

# needlesteer_program(<name> [FOLDER <subfolder>] SOURCES <files>... [LIBS <targets>...]): an
# executable of the current folder (or subfolder); it sees that folder's headers and those of the
# libraries it links.
function(needlesteer_program name)
  cmake_parse_arguments(ARG "" "FOLDER" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  needlesteer_folder_root(root ${name} ${ARG_FOLDER})
  target_include_directories(${name} PRIVATE ${root})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  needlesteer_target_defaults(${name})
endfunction()
