# Fuzz targets (docs/building.md, "Fuzzing"). Each is one source defining LLVMFuzzerTestOneInput,
# its seed corpus in corpus/<name>/ and, optionally, a libFuzzer dictionary <name>.dict here.
# needlesteer_fuzz_target(<name> SOURCES <files>... LIBS <targets>...) builds it two ways:
# - in the address sanitizer tree (NEEDLESTEER_FUZZ=ON, clang, tests/sanitizers/build.sh):
#   <name>_fuzz, linked with libFuzzer, the address and undefined-behaviour sanitizers
#   (cmake/Sanitizers.cmake). libFuzzer's coverage instrumentation is in the target's source and
#   the LIBS it names (the parsers and checks it fuzzes), not in every source: the tree's unit
#   tests then run at the sanitizers' speed, not at half of it, which is what the instrumentation
#   of the FEM code cost them;
# - in the normal build: <name>_fuzz_replay (replay_main.cpp) and two tests, "fuzz: <name>: seed
#   corpus" (every seed through the target, g++) and "fuzz: <name>: N s of libFuzzer", which runs
#   the address tree's <name>_fuzz for NEEDLESTEER_FUZZ_SECONDS (run.sh) once the test that builds
#   that tree has. A finding fails the test and stays in <build>/asan/findings/<name>/.
# A short run in ctest catches what a change breaks near the seeds; `make fuzz` is the long run.
set(NEEDLESTEER_FUZZ_SECONDS 10 CACHE STRING "Seconds of libFuzzer per fuzz target in ctest")

set(NEEDLESTEER_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(needlesteer_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NEEDLESTEER_FUZZ)
    add_executable(${name}_fuzz ${ARG_SOURCES})
    target_link_libraries(${name}_fuzz PRIVATE ${ARG_LIBS})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    foreach(target ${name}_fuzz ${ARG_LIBS})
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
    needlesteer_target_defaults(${name}_fuzz)
    set_property(GLOBAL APPEND PROPERTY NEEDLESTEER_SANITIZED_PROGRAMS ${name}_fuzz)
    return()
  endif()
  if(NEEDLESTEER_SANITIZE)  # the thread tree: no fuzz targets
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
  if(NEEDLESTEER_RUN_SANITIZED)
    set(test "fuzz: ${name}: ${NEEDLESTEER_FUZZ_SECONDS} s of libFuzzer")
    add_test(NAME ${test} COMMAND bash ${NEEDLESTEER_FUZZ_DIR}/run.sh ${NEEDLESTEER_TREE_address}
                                  ${name} ${NEEDLESTEER_FUZZ_DIR} ${NEEDLESTEER_FUZZ_SECONDS})
    set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED sanitize_address_build)
  endif()
endfunction()

needlesteer_fuzz_target(gmsh_reader SOURCES gmsh_reader_fuzz.cpp LIBS needlesteer_mesh)
needlesteer_fuzz_target(scenario_loader SOURCES scenario_loader_fuzz.cpp LIBS needlesteer_config)
needlesteer_fuzz_target(joints_csv SOURCES joints_csv_fuzz.cpp LIBS needlesteer_config)
needlesteer_fuzz_target(dds_samples SOURCES dds_samples_fuzz.cpp LIBS needlesteer_ipc)
