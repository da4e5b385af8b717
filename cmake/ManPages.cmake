# The programs' manual pages, made from their --help by scripts/help_to_man.py when installing
# (as the systemd units are), so that SEE ALSO names the documentation where it is installed;
# gzipped into share/man/man<section>. needlesteerd is a daemon, run by systemd: section 8
# (system administration); needlectl and needlesteer are user commands: section 1. Their date is
# the release's, that of the latest entry of packaging/debian/changelog.
include(GNUInstallDirs)

file(STRINGS ${PROJECT_SOURCE_DIR}/packaging/debian/changelog release_signature REGEX "^ -- "
     LIMIT_COUNT 1)
string(REGEX REPLACE "^ -- .*>  " "" release_date "${release_signature}")
set(man_page_see_also
    "--see-also \"needlesteerd(8)\" --see-also \"needlectl(1)\" --see-also \"needlesteer(1)\"")
set(man_page_docs)
foreach(doc IN LISTS user_docs)  # what cmake/Install.cmake installs into the doc directory
  list(APPEND man_page_docs --doc ${doc})
endforeach()

foreach(page IN ITEMS "needlesteerd;8" "needlectl;1" "needlesteer;1")
  list(GET page 0 program)
  list(GET page 1 section)
  install(CODE "
    set(directory \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_MANDIR}/man${section}\")
    set(page \"\${directory}/${program}.${section}.gz\")
    message(STATUS \"Installing: \${page}\")
    file(MAKE_DIRECTORY \"\${directory}\")
    execute_process(
      COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/help_to_man.py
              $<TARGET_FILE:${program}> --section ${section}
              --source \"${PROJECT_NAME} ${PROJECT_VERSION}\" --date \"${release_date}\"
              ${man_page_see_also}
              --doc-dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\" ${man_page_docs}
              --output \"\${page}\"
      COMMAND_ERROR_IS_FATAL ANY)
  " COMPONENT Runtime)
endforeach()
