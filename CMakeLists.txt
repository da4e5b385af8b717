cmake_minimum_required(VERSION 3.25)
# C is needed as well: idlc (Cyclone DDS) generates .c files, which a CXX-only project drops.
project(needlesteer VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Real-time inverse-FE controller for robotic needle insertion in soft tissue")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries link into the Python module (python/) too, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release builds keep line tables and function descriptions (-g1: backtraces with file and line,
# at no measurable compile cost, unlike -g); the packages ship the programs stripped and these in
# needlesteer-dbgsym (cmake/SplitDebugSymbols.cmake).
add_compile_options($<$<CONFIG:Release>:-g1>)

# Libraries in Debian's multiarch directory (lib/x86_64-linux-gnu) whatever the prefix, as the
# packages (prefix /usr) have them: GNUInstallDirs (cmake/Library.cmake) chooses it for /usr only,
# and the build's install rules are the packages' too. A build tree that GNUInstallDirs gave its
# "lib" before keeps it no longer; a -DCMAKE_INSTALL_LIBDIR of the user's is kept.
if(CMAKE_LIBRARY_ARCHITECTURE)
  get_property(libdir_help CACHE CMAKE_INSTALL_LIBDIR PROPERTY HELPSTRING)
  if(libdir_help STREQUAL "Object code libraries (lib)")
    unset(CMAKE_INSTALL_LIBDIR CACHE)
  endif()
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE} CACHE PATH "Object code libraries")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Warnings)
include(Library)

# The sanitizer builds (NEEDLESTEER_SANITIZE: address or thread) and the libFuzzer targets
# (NEEDLESTEER_FUZZ): clang trees of their own, which make test builds and runs
# (tests/sanitizers, docs/building.md "Sanitizers").
include(Sanitizers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

add_subdirectory(robot)
add_subdirectory(config)
add_subdirectory(fem)
find_package(CycloneDDS 0.10 REQUIRED)
add_subdirectory(idl)
add_subdirectory(ipc)

add_subdirectory(runtime)
add_subdirectory(plant)
add_subdirectory(app)
add_subdirectory(offline)

add_subdirectory(daemon)
add_subdirectory(tools)
add_subdirectory(systemd)
add_subdirectory(python)
include(Install)

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()

option(NEEDLESTEER_BENCH "Build the benchmarks in bench/" ON)
if(NEEDLESTEER_BENCH)
  add_subdirectory(bench)
endif()
