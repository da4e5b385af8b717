# Fuzz targets (docs/building.md, "Fuzzing"). Each is one source defining LLVMFuzzerTestOneInput,
# its seed corpus in corpus/<name>/ and, optionally, a libFuzzer dictionary <name>.dict here.
# needlesteer_fuzz_target(<name> SOURCES <files>... LIBS <targets>...) builds it two ways:
# - in the fuzz build (NEEDLESTEER_FUZZ=ON, clang): <name>_fuzz, linked with libFuzzer and the
#   address and undefined-behaviour sanitizers (cmake/Fuzz.cmake);
# - in the normal build: <name>_fuzz_replay (replay_main.cpp) and two tests, "fuzz: <name>: seed
#   corpus" (every seed through the target, g++) and "fuzz: <name>: N s of libFuzzer", which runs
#   the fuzz build's <name>_fuzz for NEEDLESTEER_FUZZ_SECONDS (run.sh) after the test that builds
#   it (build.sh, in <build>/fuzz). A finding fails the test and stays in
#   <build>/fuzz/findings/<name>/.
# A short run in ctest catches what a change breaks near the seeds; `make fuzz` is the long run.
set(NEEDLESTEER_FUZZ_SECONDS 10 CACHE STRING "Seconds of libFuzzer per fuzz target in ctest")
option(NEEDLESTEER_FUZZ_TESTS "Run the libFuzzer targets (a clang build in <build>/fuzz) in ctest" ON)

set(NEEDLESTEER_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(NEEDLESTEER_FUZZ_BUILD ${PROJECT_BINARY_DIR}/fuzz)

# The build is one compiler at a time, as a test takes one of ctest's slots, and it goes first
# (COST): from a clean tree it is the longest test, and the other tests run beside it.
if(NOT NEEDLESTEER_FUZZ AND NEEDLESTEER_FUZZ_TESTS)
  set(build_test "fuzz: build the libFuzzer targets (clang, in build/fuzz)")
  add_test(NAME ${build_test} COMMAND bash ${NEEDLESTEER_FUZZ_DIR}/build.sh ${PROJECT_SOURCE_DIR}
                                      ${NEEDLESTEER_FUZZ_BUILD} 1)
  set_tests_properties(${build_test} PROPERTIES FIXTURES_SETUP fuzz_build TIMEOUT 2400
                                                COST 100000)
endif()

function(needlesteer_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NEEDLESTEER_FUZZ)
    add_executable(${name}_fuzz ${ARG_SOURCES})
    target_link_libraries(${name}_fuzz PRIVATE ${ARG_LIBS})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    needlesteer_target_defaults(${name}_fuzz)
    return()
  endif()
  set(corpus ${NEEDLESTEER_FUZZ_DIR}/corpus/${name})
  if(NOT IS_DIRECTORY ${corpus})
    message(FATAL_ERROR "fuzz target ${name}: no seed corpus ${corpus}")
  endif()
  add_executable(${name}_fuzz_replay replay_main.cpp ${ARG_SOURCES})
  target_link_libraries(${name}_fuzz_replay PRIVATE ${ARG_LIBS})
  needlesteer_target_defaults(${name}_fuzz_replay)
  add_test(NAME "fuzz: ${name}: seed corpus" COMMAND ${name}_fuzz_replay ${corpus})
  if(NEEDLESTEER_FUZZ_TESTS)
    add_test(NAME "fuzz: ${name}: ${NEEDLESTEER_FUZZ_SECONDS} s of libFuzzer"
             COMMAND bash ${NEEDLESTEER_FUZZ_DIR}/run.sh ${NEEDLESTEER_FUZZ_BUILD} ${name}
                     ${NEEDLESTEER_FUZZ_DIR} ${NEEDLESTEER_FUZZ_SECONDS})
    set_tests_properties("fuzz: ${name}: ${NEEDLESTEER_FUZZ_SECONDS} s of libFuzzer" PROPERTIES
                         FIXTURES_REQUIRED fuzz_build)
  endif()
endfunction()

needlesteer_fuzz_target(gmsh_reader SOURCES gmsh_reader_fuzz.cpp LIBS needlesteer_mesh)
needlesteer_fuzz_target(scenario_loader SOURCES scenario_loader_fuzz.cpp LIBS needlesteer_config)
needlesteer_fuzz_target(joints_csv SOURCES joints_csv_fuzz.cpp LIBS needlesteer_config)
needlesteer_fuzz_target(dds_samples SOURCES dds_samples_fuzz.cpp LIBS needlesteer_ipc)
