# The fuzz build (NEEDLESTEER_FUZZ=ON, tests/fuzz/build.sh): clang's libFuzzer with the address
# and undefined-behaviour sanitizers. Every source is instrumented for libFuzzer's coverage
# (fuzzer-no-link); only the fuzz targets link libFuzzer itself (tests/fuzz/CMakeLists.txt). Any
# undefined behaviour aborts (no recovery), so that libFuzzer keeps the input.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "NEEDLESTEER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14, "
                      "not ${CMAKE_CXX_COMPILER_ID}")
endif()
# -O1: sanitized code at -O0 runs several times slower, and the inputs a fuzzer tries per second
# are what finds bugs; the build type is Debug, so assertions stay on.
add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined,fuzzer-no-link
                    -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)
