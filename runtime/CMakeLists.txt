# What owns threads and lock-free hand-overs (ARCHITECTURE.md section 6): the compliance source of
# the async mode and its worker thread, the in-process queue and mailbox, a fixed-rate loop's
# schedule (needlesteerd's control thread, the plant process), and the insertion session every
# program runs (needlesteer run, needlesteerd). Below ipc/: no DDS here.
needlesteer_library(needlesteer_runtime
  SOURCES command_guard.cpp compliance_source.cpp cycle_clock.cpp insertion_session.cpp progress_limiter.cpp
          thread_scheduling.cpp
          joint_approach.cpp measurement_feedback.cpp thread_pools.cpp
  PUBLIC needlesteer_inverse needlesteer_sim needlesteer_config
  PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
