# The path to follow (in): up to 64 waypoints in the gel rest frame G, x y z each.
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 sequence_number
uint32 point_count
float64[192] points_g_m
