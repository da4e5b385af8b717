include(Catch)

# Catch2's main and its whole implementation (CATCH_CONFIG_MAIN), compiled once for every test
# program: in each program's own unity batch it was the costliest part of the build (16 s at -O2
# per program, measured) and of the lint's units.
add_library(needlesteer_test_main STATIC test_main.cpp)
target_link_libraries(needlesteer_test_main PUBLIC Catch2::Catch2)
needlesteer_target_defaults(needlesteer_test_main)

# The sanitizer trees (tests/sanitizers, docs/building.md "Sanitizers"): clang builds in
# <build>/asan (ASan + UBSan, and the libFuzzer targets) and <build>/tsan (TSan). In this tree a
# test builds each, one compiler at a time and first (COST: from clean they are the longest
# tests, and the others run beside them); the test programs marked SANITIZE then run from them.
# In a sanitizer tree (NEEDLESTEER_SANITIZE) those programs are the target sanitizer_tests.
option(NEEDLESTEER_SANITIZER_TESTS
       "Build the sanitizer trees and run the SANITIZE test programs and the fuzz targets in ctest" ON)
set(NEEDLESTEER_SANITIZER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers)
set(NEEDLESTEER_TREE_NAME_address asan)
set(NEEDLESTEER_TREE_NAME_thread tsan)
foreach(kind address thread)
  set(NEEDLESTEER_TREE_${kind} ${PROJECT_BINARY_DIR}/${NEEDLESTEER_TREE_NAME_${kind}})
endforeach()
set(NEEDLESTEER_RUN_SANITIZED OFF)
if(NOT NEEDLESTEER_SANITIZE AND NEEDLESTEER_SANITIZER_TESTS)
  set(NEEDLESTEER_RUN_SANITIZED ON)
  foreach(kind address thread)
    set(build_test "sanitize: ${kind}: build the clang tree (${NEEDLESTEER_TREE_NAME_${kind}}/ in the build folder)")
    add_test(NAME ${build_test}
             COMMAND bash ${NEEDLESTEER_SANITIZER_DIR}/build.sh ${PROJECT_SOURCE_DIR}
                     ${NEEDLESTEER_TREE_${kind}} ${kind} 1)
    set_tests_properties(${build_test} PROPERTIES FIXTURES_SETUP sanitize_${kind}_build
                         TIMEOUT 2400 COST 100000 LABELS sanitize)
  endforeach()
  # The runner itself: a race, a heap overflow and a signed overflow each fail it, with the
  # report, also from a child process; a clean program passes.
  add_test(NAME "sanitize: run.sh fails on any report, a child process's too, and passes a clean run"
           COMMAND bash ${NEEDLESTEER_SANITIZER_DIR}/run_test.sh
                   ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_run_test)
  set_tests_properties("sanitize: run.sh fails on any report, a child process's too, and passes a clean run"
                       PROPERTIES LABELS sanitize)
endif()

# needlesteer_test(<name> SOURCES ... LIBS ...): one Catch2 executable, its cases registered in ctest.
# SERIAL: its cases run alone (timing-sensitive: a control loop against the wall clock).
# FIXTURE <name>: its cases need that ctest fixture (a test that makes their files) to run first.
# SANITIZE <kinds>: the program runs under those sanitizers too (address, thread), as one test
# "sanitize: <kind>: <name>" from the sanitizer tree, on the cases SANITIZE_CASES selects (a
# Catch2 test spec; all by default): those small enough for CI's budget, tagged [sanitize].
# "-w NoTests": a registered name that matches no case fails (a ';' in a case's name splits it,
# and the pieces would pass having run nothing).
function(needlesteer_test name)
  cmake_parse_arguments(ARG "SERIAL" "FIXTURE;SANITIZE_CASES" "SOURCES;LIBS;SANITIZE" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE needlesteer_test_main ${ARG_LIBS})
  needlesteer_target_defaults(${name})
  if(NEEDLESTEER_SANITIZE)  # a sanitizer tree: run from the main tree's tests, not its own
    if(NEEDLESTEER_SANITIZE IN_LIST ARG_SANITIZE)
      set_property(GLOBAL APPEND PROPERTY NEEDLESTEER_SANITIZED_PROGRAMS ${name})
    endif()
    return()
  endif()
  set(properties "")
  if(ARG_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  if(ARG_FIXTURE)
    list(APPEND properties FIXTURES_REQUIRED ${ARG_FIXTURE})
  endif()
  if(properties)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS -w NoTests
                         PROPERTIES ${properties})
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS -w NoTests)
  endif()
  if(NEEDLESTEER_RUN_SANITIZED)
    foreach(kind IN LISTS ARG_SANITIZE)
      set(test "sanitize: ${kind}: ${name}")
      add_test(NAME ${test} COMMAND bash ${NEEDLESTEER_SANITIZER_DIR}/run.sh
                                    ${NEEDLESTEER_TREE_${kind}} ${kind} ${name} -w NoTests
                                    ${ARG_SANITIZE_CASES})
      set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED sanitize_${kind}_build
                           TIMEOUT 1800 LABELS sanitize)
      if(ARG_SERIAL)
        set_tests_properties(${test} PROPERTIES RUN_SERIAL TRUE)
      endif()
    endforeach()
  endif()
endfunction()

needlesteer_test(robot_tests
  SOURCES robot_kinematics_test.cpp robot_ik_test.cpp robot_realtime_test.cpp
          allocation_counter.cpp
  LIBS needlesteer_robot
  SANITIZE address)

needlesteer_test(config_tests
  SOURCES config_test.cpp
  LIBS needlesteer_config
  SANITIZE address)
target_compile_definitions(config_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

needlesteer_test(cli_tests
  SOURCES cli_test.cpp run_cli_test.cpp controller_run_test.cpp closed_loop_run_test.cpp
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             NEEDLESTEER_TOOL="$<TARGET_FILE:needlesteer>")
add_dependencies(cli_tests needlesteer)

needlesteer_test(offline_tests
  SOURCES offline_test.cpp offline_worker_test.cpp
  LIBS needlesteer_offline)
target_compile_definitions(offline_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

needlesteer_test(mesh_tests
  SOURCES mesh_test.cpp
  LIBS needlesteer_mesh
  SANITIZE address)
target_compile_definitions(mesh_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

needlesteer_test(solve_tests
  SOURCES solve_test.cpp
  LIBS needlesteer_solve
  SANITIZE address)

needlesteer_test(gel_tests
  SOURCES gel_test.cpp allocation_counter.cpp
  LIBS needlesteer_gel
  SANITIZE address)

needlesteer_test(needle_tests
  SOURCES needle_test.cpp allocation_counter.cpp
  LIBS needlesteer_needle
  SANITIZE address)

needlesteer_test(constraint_tests
  SOURCES nlcp_test.cpp compliance_test.cpp allocation_counter.cpp
  LIBS needlesteer_constraint needlesteer_gel
  SANITIZE address)

needlesteer_test(insertion_tests
  SOURCES insertion_test.cpp
  LIBS needlesteer_sim needlesteer_config
  SANITIZE address
  # Under ASan and UBSan at -O1 the insertion runs some 90 times slower than in Release: the
  # cases that step a needle into the gel take minutes each. Those tagged step it, free and
  # buckling.
  SANITIZE_CASES [sanitize])
target_compile_definitions(insertion_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

needlesteer_test(registration_tests
  SOURCES registration_test.cpp
  LIBS needlesteer_inverse needlesteer_config
  SANITIZE address)

needlesteer_test(runtime_tests
  SOURCES compliance_source_test.cpp lockfree_test.cpp thread_pools_test.cpp
          progress_limiter_test.cpp
  LIBS needlesteer_runtime
  SANITIZE thread)
target_compile_definitions(runtime_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

needlesteer_test(inverse_tests
  SOURCES inverse_test.cpp
  LIBS needlesteer_inverse needlesteer_config
  SANITIZE address)
target_compile_definitions(inverse_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

needlesteer_test(ipc_tests
  SOURCES ipc_test.cpp ros2_types_test.cpp ros2_samples_test.cpp
  LIBS needlesteer_ipc
  SANITIZE address)
target_compile_definitions(ipc_tests PRIVATE NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The interface filter (ipc/interface_filter) in a network namespace of its own, linked to a peer
# namespace (tests/in_netns.sh; root only, skipped otherwise).
add_executable(netns_tests interface_filter_test.cpp)
target_link_libraries(netns_tests PRIVATE needlesteer_test_main needlesteer_ipc)
needlesteer_target_defaults(netns_tests)
set_property(TARGET netns_tests PROPERTY CROSSCOMPILING_EMULATOR
             ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh)
catch_discover_tests(netns_tests TEST_PREFIX "netns_tests: " EXTRA_ARGS -w NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)

needlesteer_test(daemon_tests
  SOURCES daemon_test.cpp loop_pieces_test.cpp daemon_blas_test.cpp
  LIBS needlesteer_daemon
  SANITIZE thread)

needlesteer_test(control_step_tests
  SOURCES control_step_realtime_test.cpp allocation_counter.cpp thread_pool_counter.cpp
  LIBS needlesteer_daemon needlesteer_plant ${CMAKE_DL_LIBS}
  SANITIZE thread)

# The fault boundaries and the reset, on whole control cycles (SERIAL: the reset's cycles are
# timed against the period).
needlesteer_test(fault_boundary_tests SERIAL
  SOURCES fault_boundary_test.cpp allocation_counter.cpp
  LIBS needlesteer_daemon
  SANITIZE thread)

needlesteer_test(safety_tests
  SOURCES safety_test.cpp restart_safety_test.cpp
  LIBS needlesteer_daemon
  SANITIZE thread
  # All but the two insertions to the path's end (2 minutes of the 2.5 under TSan).
  SANITIZE_CASES [sanitize])

# needlesteerd with faults injected through its sessions' seam (tests/fault_injection.hpp; never
# installed): the end-to-end tests of the fault boundaries, the deadlines and the watchdog run it.
add_executable(fault_injecting_daemon fault_injecting_daemon.cpp)
target_link_libraries(fault_injecting_daemon PRIVATE needlesteer_daemon)
needlesteer_target_defaults(fault_injecting_daemon)

needlesteer_test(daemon_e2e_tests SERIAL
  SOURCES daemon_e2e_test.cpp closed_loop_e2e_test.cpp ros2_e2e_test.cpp
  LIBS needlesteer_ipc needlesteer_runtime nlohmann_json::nlohmann_json
  SANITIZE thread
  # Each thread of needlesteerd at work, under TSan in CI's budget: an insertion, inputs refused,
  # a trajectory loaded, a stall, a kill and restart against a plant.
  SANITIZE_CASES [sanitize])
target_compile_definitions(daemon_e2e_tests PRIVATE
  NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NEEDLESTEERD="$<TARGET_FILE:needlesteerd>"
  FAULT_INJECTING_DAEMON="$<TARGET_FILE:fault_injecting_daemon>"
  NEEDLECTL="$<TARGET_FILE:needlectl>"
  NEEDLESTEER_TOOL="$<TARGET_FILE:needlesteer>"
  IOX_ROUDI="${IOX_ROUDI}")
add_dependencies(daemon_e2e_tests needlesteerd fault_injecting_daemon needlectl needlesteer)

# The installed systemd units verify without warnings (needs the programs built: ctest after make).
add_test(NAME "systemd: the installed units pass systemd-analyze verify"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/systemd_units_test.sh ${PROJECT_BINARY_DIR})

# The robot's URDF: check_urdf parses it, and its kinematics, from its joints alone, is the model's.
add_test(NAME "urdf: check_urdf parses the robot's URDF, whose forward kinematics is the model's at five poses within 1e-6 m"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/urdf_test.py
                 --needlesteer $<TARGET_FILE:needlesteer>)

# RViz's configuration names the daemon's default topics, frames and marker namespaces.
add_test(NAME "rviz: needlesteer.rviz shows the default topics, frames and every marker namespace"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/rviz_config_test.py
                 ${PROJECT_SOURCE_DIR})

# The layering (ARCHITECTURE.md section 6): the repository's includes climb no layer, and the
# checker refuses a tree with deliberate violations (scripts/check_layers.py).
add_test(NAME "layers: no include climbs a layer; deliberate violations are refused"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR})

# The ROS 2 interface package is the IDL's, and a package that differs is refused
# (scripts/idl_to_ros2_msgs.py --check).
add_test(NAME "ros2: needlesteer_msgs is the interface of idl/; a package that differs is refused"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros2_msgs_test.py ${PROJECT_SOURCE_DIR})

# The standard ROS 2 messages' DDS IDL is what Debian's rosidl_adapter makes of the upstream .msg
# files (scripts/ros2_dds_idl.py --check), under ROS 2's wire names; a tree that differs is refused.
add_test(NAME "ros2: idl/ros2 is what rosidl_adapter makes of the upstream .msg files; a tree that differs is refused"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros2_dds_idl_test.py ${PROJECT_SOURCE_DIR})

# The ROS 2 DDS profile (config/dds/ros2.xml): found by multicast from the other end of a link,
# on ROS_DOMAIN_ID, in network namespaces of the test's own (root only, skipped otherwise).
add_test(NAME "ros2: needlesteerd on the ROS 2 profile is found by multicast across a link, on ROS_DOMAIN_ID"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh bash
                 ${CMAKE_CURRENT_SOURCE_DIR}/ros2_profile_test.sh $<TARGET_FILE:needlesteerd>
                 $<TARGET_FILE:needlectl> ${PROJECT_SOURCE_DIR})
set_tests_properties("ros2: needlesteerd on the ROS 2 profile is found by multicast across a link, on ROS_DOMAIN_ID"
                     PROPERTIES SKIP_RETURN_CODE 77)

# Installing (cmake/Install.cmake): into a staging root, a find_package(needlesteer) consumer and
# the installed programs; and make package's Debian packages, lintian's verdict on them included.
add_test(NAME "install: a staging root builds a find_package(needlesteer) consumer and runs the installed daemon"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
add_test(NAME "package: make package builds needlesteer, -dev and -dbgsym .debs that lintian accepts and apt can install"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR})

# The Python module (python/, docs/PYTHON.md): its runs are needlesteer run's, and the example
# script plots one.
add_test(NAME "python: the module's run, trace and summary are needlesteer run's; sweeps and errors"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_test.py
                 $<TARGET_FILE_DIR:needlesteer_python> $<TARGET_FILE:needlesteer>)
add_test(NAME "python: the example script plots a run"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/python/examples/plot_run.py --nodes 300
                 --max-steps 80 --out ${CMAKE_CURRENT_BINARY_DIR}/python_example.png)
set_tests_properties("python: the example script plots a run" PROPERTIES
                     ENVIRONMENT PYTHONPATH=$<TARGET_FILE_DIR:needlesteer_python>)

# Steering in every direction: the default path turned about its insertion axis,
# mirrored and with the gel yawed (600 nodes, the first half of the path), each within twice the
# unturned path's mean and max error and clear of its obstacle (tools/eval/directions.py --check).
add_test(NAME "steering: the path turned, mirrored and with the gel yawed is followed as the path"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/eval/directions.py
                 --build ${PROJECT_BINARY_DIR} --nodes 600 --short --check --jobs 1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/directions)

# Cross-vendor: a Fast DDS client of the daemon (tests/fastdds).
add_subdirectory(fastdds)

# Fuzz targets: their seed corpora replayed here, and a bounded libFuzzer run of each in a clang
# build of their own (tests/fuzz/CMakeLists.txt, docs/building.md "Fuzzing").
add_subdirectory(fuzz)
# DDS Security: the test PKI (scripts/make-test-pki, never committed) is made into the build folder
# by a fixture, with a second one as "another CA"; the daemon's cases run alone (SERIAL).
set(NEEDLESTEER_TEST_PKI ${PROJECT_BINARY_DIR}/test-pki/needlesteer)
set(NEEDLESTEER_TEST_PKI_OTHER ${PROJECT_BINARY_DIR}/test-pki/other)
add_test(NAME "security: the test PKI"
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-test-pki ${NEEDLESTEER_TEST_PKI})
add_test(NAME "security: another CA's test PKI"
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-test-pki ${NEEDLESTEER_TEST_PKI_OTHER})
set_tests_properties("security: the test PKI" "security: another CA's test PKI"
                     PROPERTIES FIXTURES_SETUP test_pki)
needlesteer_test(daemon_security_tests SERIAL FIXTURE test_pki
  SOURCES daemon_security_test.cpp
  LIBS needlesteer_ipc)
target_compile_definitions(daemon_security_tests PRIVATE
  NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NEEDLESTEERD="$<TARGET_FILE:needlesteerd>"
  NEEDLECTL="$<TARGET_FILE:needlectl>"
  TEST_PKI="${NEEDLESTEER_TEST_PKI}"
  TEST_PKI_OTHER="${NEEDLESTEER_TEST_PKI_OTHER}")
add_dependencies(daemon_security_tests needlesteerd needlectl)

# A sanitizer tree's programs to build (tests/sanitizers/build.sh): the SANITIZE ones of its kind,
# and the fuzz targets (tests/fuzz).
if(NEEDLESTEER_SANITIZE)
  get_property(programs GLOBAL PROPERTY NEEDLESTEER_SANITIZED_PROGRAMS)
  add_custom_target(sanitizer_tests)
  add_dependencies(sanitizer_tests ${programs})
endif()
