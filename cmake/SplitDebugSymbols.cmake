# Run by CPack on the staged packages (CPACK_PRE_BUILD_SCRIPTS, cmake/Package.cmake), as Debian's
# dh_strip does: each ELF program or shared object of needlesteer is stripped, its symbols and
# debugging information moved into needlesteer-dbgsym as /usr/lib/debug/.build-id/<xx>/<rest>.debug
# (gdb finds them there by the binary's build ID) and linked back (.gnu_debuglink); the static
# libraries of needlesteer-dev lose their debugging information, which no program of theirs keeps.
cmake_minimum_required(VERSION 3.25)
set(stage ${CPACK_TEMPORARY_DIRECTORY})
set(debug_root ${stage}/${CPACK_NEEDLESTEER_DEBUG_COMPONENT})
set(not_shipped --remove-section=.comment --remove-section=.note)

function(run)
  execute_process(COMMAND ${ARGV} COMMAND_ERROR_IS_FATAL ANY)
endfunction()

function(split_symbols binary)
  execute_process(COMMAND readelf --notes ${binary} OUTPUT_VARIABLE notes
                  COMMAND_ERROR_IS_FATAL ANY)
  if(NOT notes MATCHES "Build ID: ([0-9a-f][0-9a-f])([0-9a-f]+)")
    message(FATAL_ERROR "${binary} has no build ID: its symbols could not be found by it")
  endif()
  set(symbols ${debug_root}/usr/lib/debug/.build-id/${CMAKE_MATCH_1}/${CMAKE_MATCH_2}.debug)
  get_filename_component(directory ${symbols} DIRECTORY)
  file(MAKE_DIRECTORY ${directory})
  run(objcopy --only-keep-debug --compress-debug-sections ${binary} ${symbols})
  file(CHMOD ${symbols} PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  run(objcopy --strip-unneeded ${not_shipped} ${binary})
  run(objcopy --add-gnu-debuglink=${symbols} ${binary})
endfunction()

foreach(component IN LISTS CPACK_NEEDLESTEER_STRIPPED_COMPONENTS)
  file(GLOB_RECURSE files LIST_DIRECTORIES false ${stage}/${component}/*)
  foreach(file IN LISTS files)
    if(IS_SYMLINK ${file})
      continue()
    endif()
    file(READ ${file} magic LIMIT 8 HEX)
    if(magic MATCHES "^7f454c46")  # ELF
      split_symbols(${file})
    elseif(magic STREQUAL "213c617263683e0a")  # "!<arch>\n": a static library
      run(objcopy --strip-debug ${not_shipped} ${file})
    endif()
  endforeach()
endforeach()
