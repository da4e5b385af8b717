# The layer order of docs/ARCHITECTURE.md section 6, read from its ```layers block (stated there
# once; scripts/check_layers.py reads the same block for the includes), and the check that no
# target of the project links a library of a layer above its own or of a peer: the build refuses
# what the design forbids at configure time, naming the target, the library and their layers.
# Block format: one layer a line, the highest first; folders on one line are peers; "#" starts a
# comment. A folder's layer holds its subfolders too (tools/needlectl is in tools), the longest listed
# prefix deciding (fem/sim is its own layer, not fem's).
set(NEEDLESTEER_LAYERS_FILE ${PROJECT_SOURCE_DIR}/docs/ARCHITECTURE.md)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${NEEDLESTEER_LAYERS_FILE})

# needlesteer_read_layers(<file>): sets NEEDLESTEER_LAYER_FOLDERS (every folder of the block) and
# NEEDLESTEER_LAYER_RANK_<folder> (0 for the bottom layer) in the caller's scope; a file without
# exactly one well-formed block is a FATAL_ERROR naming it.
function(needlesteer_read_layers file)
  set(fence "```layers")
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} is missing: the layer order is read from its ${fence} block")
  endif()
  file(READ ${file} text)
  string(FIND "\n${text}" "\n${fence}\n" first)
  string(FIND "\n${text}" "\n${fence}\n" last REVERSE)
  if(first EQUAL -1)
    message(FATAL_ERROR "${file}: no ${fence} block (section 6): the layer order is stated there")
  elseif(NOT first EQUAL last)
    message(FATAL_ERROR "${file}: a second ${fence} block: the layer order is stated once")
  endif()
  string(LENGTH "${fence}\n" fence_length)
  math(EXPR start "${first} + ${fence_length}")
  string(SUBSTRING "\n${text}" ${start} -1 rest)
  string(FIND "${rest}" "\n```" end)
  if(end EQUAL -1)
    message(FATAL_ERROR "${file}: the ${fence} block is not closed")
  endif()
  string(SUBSTRING "${rest}" 0 ${end} block)
  string(REGEX REPLACE "#[^\n]*" "" block "${block}")
  string(REGEX MATCH "[^a-z0-9_/ \t\n]+" garbled "${block}")
  if(NOT garbled STREQUAL "")
    message(FATAL_ERROR "${file}: the ${fence} block holds '${garbled}': folder names only")
  endif()
  string(REPLACE "\n" ";" lines "${block}")
  set(layers "")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    if(NOT line STREQUAL "")
      list(PREPEND layers "${line}")  # the block is top first; the ranks count from the bottom
    endif()
  endforeach()
  list(LENGTH layers count)
  if(count LESS 2)
    message(FATAL_ERROR "${file}: the ${fence} block holds fewer than two layers")
  endif()
  set(folders "")
  set(rank 0)
  foreach(layer IN LISTS layers)
    string(REGEX REPLACE "[ \t]+" ";" peers "${layer}")
    foreach(folder IN LISTS peers)
      if(NOT folder MATCHES "^[a-z][a-z0-9_]*(/[a-z][a-z0-9_]*)*$")
        message(FATAL_ERROR "${file}: the ${fence} block holds '${folder}': not a folder name")
      elseif(folder IN_LIST folders)
        message(FATAL_ERROR "${file}: the ${fence} block lists ${folder} twice")
      endif()
      list(APPEND folders ${folder})
      set(NEEDLESTEER_LAYER_RANK_${folder} ${rank} PARENT_SCOPE)
    endforeach()
    math(EXPR rank "${rank} + 1")
  endforeach()
  set(NEEDLESTEER_LAYER_FOLDERS ${folders} PARENT_SCOPE)
endfunction()

needlesteer_read_layers(${NEEDLESTEER_LAYERS_FILE})

# needlesteer_layered_target(<target> <folder>): the target, of that folder (relative to the
# repository root), is checked by needlesteer_check_layer_links at the end of the configure.
function(needlesteer_layered_target target folder)
  set_property(TARGET ${target} PROPERTY NEEDLESTEER_FOLDER ${folder})
  set_property(GLOBAL APPEND PROPERTY NEEDLESTEER_LAYERED_TARGETS ${target})
endfunction()

# needlesteer_layer_of(<out-var> <folder> <target>): the block's folder that holds <folder> (the
# longest match); a target whose folder is in no layer is a FATAL_ERROR.
function(needlesteer_layer_of out folder target)
  set(best "")
  foreach(candidate IN LISTS NEEDLESTEER_LAYER_FOLDERS)
    string(LENGTH "${candidate}" length)
    string(LENGTH "${best}" best_length)
    if(folder STREQUAL candidate OR folder MATCHES "^${candidate}/")
      if(length GREATER best_length)
        set(best ${candidate})
      endif()
    endif()
  endforeach()
  if(best STREQUAL "")
    message(FATAL_ERROR "${target}: its folder ${folder}/ is in no layer of the ```layers block "
                        "of ${NEEDLESTEER_LAYERS_FILE}")
  endif()
  set(${out} ${best} PARENT_SCOPE)
endfunction()

# Every layered target may link libraries of its own layer's folder and of lower layers. Only the
# direct links are looked at: each linked library's own links are checked as that target's. Run
# once the whole tree is configured, as a library may be linked before its folder is added.
function(needlesteer_check_layer_links)
  get_property(targets GLOBAL PROPERTY NEEDLESTEER_LAYERED_TARGETS)
  set(refused "")
  foreach(target IN LISTS targets)
    get_target_property(folder ${target} NEEDLESTEER_FOLDER)
    needlesteer_layer_of(own ${folder} ${target})
    get_target_property(links ${target} LINK_LIBRARIES)
    if(links MATCHES "-NOTFOUND$")
      continue()
    endif()
    foreach(link IN LISTS links)
      if(NOT TARGET "${link}")
        continue()  # a system library, or CMake's marker of a link from another folder
      endif()
      get_target_property(link_folder ${link} NEEDLESTEER_FOLDER)
      if(link_folder MATCHES "-NOTFOUND$")
        continue()  # a third-party or generated target
      endif()
      needlesteer_layer_of(theirs ${link_folder} ${link})
      set(rank ${NEEDLESTEER_LAYER_RANK_${own}})
      set(link_rank ${NEEDLESTEER_LAYER_RANK_${theirs}})
      set(what "${target} (${folder}/, layer ${own}) links")
      string(APPEND what " ${link} (${link_folder}/, layer ${theirs})")
      if(link_rank GREATER rank)
        list(APPEND refused "  ${what}: a layer above its own")
      elseif(link_rank EQUAL rank AND NOT theirs STREQUAL own)
        list(APPEND refused "  ${what}: peers (what both need belongs in a layer below them)")
      endif()
    endforeach()
  endforeach()
  if(NOT refused STREQUAL "")
    list(JOIN refused "\n" lines)
    message(FATAL_ERROR "Links that climb the layers of ${NEEDLESTEER_LAYERS_FILE} "
                        "(section 6, its ```layers block):\n${lines}")
  endif()
endfunction()

cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL needlesteer_check_layer_links)
