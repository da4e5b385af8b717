# Progress along the path (in): c in [0, 1].
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 sequence_number
float64 progress
