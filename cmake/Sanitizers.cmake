# The sanitizer builds (docs/building.md, "Sanitizers"): NEEDLESTEER_SANITIZE names them.
# - address: AddressSanitizer and UndefinedBehaviorSanitizer; any undefined behaviour aborts (no
#   recovery), so that a test, or libFuzzer, stops at it;
# - thread: ThreadSanitizer.
# Both at -O1: sanitized code at -O0 runs several times slower, and a Debug build keeps the
# assertions (Eigen's index checks among them). Line tables only (-gline-tables-only): the reports'
# stacks have their files and lines, and the thread tree builds in 11 % less CPU time than with
# -g (376 CPU-seconds against 422). The libraries of Debian's packages (Cyclone DDS,
# OpenBLAS, CHOLMOD) are not instrumented: tests/sanitizers/tsan.supp says what that costs.
# NEEDLESTEER_FUZZ (clang, with address) adds the libFuzzer targets of tests/fuzz, with libFuzzer's
# coverage instrumentation in their own sources and the libraries they fuzz (tests/fuzz).
set(NEEDLESTEER_SANITIZE "" CACHE STRING "Sanitizers to build with: address (ASan + UBSan), thread (TSan) or none")
if(NOT NEEDLESTEER_SANITIZE)  # "", or OFF cached by a tree configured when this was an option
  set_property(CACHE NEEDLESTEER_SANITIZE PROPERTY VALUE "")
  set_property(CACHE NEEDLESTEER_SANITIZE PROPERTY TYPE STRING)
endif()
set_property(CACHE NEEDLESTEER_SANITIZE PROPERTY STRINGS "" address thread)
option(NEEDLESTEER_FUZZ "Build the libFuzzer targets (tests/fuzz): clang, NEEDLESTEER_SANITIZE=address" OFF)

if(NEEDLESTEER_SANITIZE STREQUAL "address")
  add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
elseif(NEEDLESTEER_SANITIZE STREQUAL "thread")
  add_compile_options(-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=thread)
  add_link_options(-fsanitize=thread)
elseif(NOT NEEDLESTEER_SANITIZE STREQUAL "")
  message(FATAL_ERROR "NEEDLESTEER_SANITIZE is '${NEEDLESTEER_SANITIZE}': allowed are address "
                      "(ASan + UBSan), thread (TSan) and \"\" (none)")
endif()

if(NEEDLESTEER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NEEDLESTEER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14, "
                        "not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT NEEDLESTEER_SANITIZE STREQUAL "address")
    message(FATAL_ERROR "NEEDLESTEER_FUZZ needs NEEDLESTEER_SANITIZE=address, not "
                        "'${NEEDLESTEER_SANITIZE}': the fuzz targets stop at what ASan and UBSan find")
  endif()
endif()
