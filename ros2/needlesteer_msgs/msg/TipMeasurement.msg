# A tip tracker's reading (in, optional; docs/DAEMON.md "Closed loop"): where the needle's
# tip was, in the world frame W, and its axis direction there (a unit vector). stamp: the
# wall-clock time (CLOCK_REALTIME) the reading describes, not when it was sent: the
# tracker's latency is in it.
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 sequence_number
float64[3] position_w_m
float64[3] direction_w
