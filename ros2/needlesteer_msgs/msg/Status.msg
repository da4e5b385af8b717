# The daemon's health (out, a few hertz). state: 0 idle, 1 ready, 2 approach, 3 inserting,
# 4 hold, 5 done, 6 fault; hold_reason: why it holds (in HOLD).
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint8 state
string<=255 fault_reason
float64 step_time_p50_s
float64 step_time_p99_s
float64 step_time_max_s
# how late the control thread woke after its deadlines
float64 wakeup_latency_p50_s
float64 wakeup_latency_p99_s
float64 wakeup_latency_max_s
uint32 cycles
uint32 overruns
uint32 skipped_cycles
float64 linearization_age_s
uint32 constraint_count
# rest arc length of the path being followed
float64 path_length_m
# the trajectory followed (0: the scenario's own)
uint32 trajectory_sequence_number
# the last one refused (0: none)
uint32 trajectory_rejected_sequence_number
# why it was refused
string<=255 trajectory_error
# The insertion's tracking as the session scores it (from the first cycle after the
# puncture, the rule of needlesteer run's summary): cycles counted, mean and largest
# |t(c) - tip|, and the last step's: at the end, how far from the target the insertion
# ended. DONE only within done_tolerance_m of it (daemon.done_tolerance_m); farther, FAULT.
uint32 tracked_cycles
float64 target_error_mean_m
float64 target_error_max_m
float64 target_error_final_m
float64 done_tolerance_m
# The input guards (docs/SAFETY.md): the progress the controller follows (the setpoint,
# its changes limited to daemon.max_progress_rate_per_s), the cycles it was so limited,
# and the samples the DDS reader refused (not finite, out of range), with the last reason.
float64 progress
uint32 progress_limited_cycles
uint32 rejected_sample_count
string<=255 rejected_sample_reason
# The daemon's heap in use (glibc's count of allocated bytes, read by the publisher
# thread): its growth over hours is a leak (bench/soak_bench).
uint64 heap_in_use_bytes
# Why the state is HOLD: paused, the setpoint stale, or the closed loop's measurement
# stale; outside HOLD, why no joint command is sent yet (DDS discovery's wait, or an
# expected robot driver's pose not known: "... START refused"); "" otherwise.
string<=255 hold_reason
# The closed loop on the measurements (feedback.mode: 0 none, 1 tip, 2 tip and markers),
# this insertion's: the newest accepted tip measurement's age (inf before the first),
# the tip measurements accepted, the measurements the registration refused (stale, from
# the future, outliers; the reader's own refusals are rejected_sample_count's) with the
# last one's reason, and |measured - modelled tip| after the newest correction.
uint8 feedback_mode
float64 measurement_age_s
uint32 measurements_accepted
uint32 measurements_refused
string<=255 measurement_refusal_reason
float64 registration_innovation_m
