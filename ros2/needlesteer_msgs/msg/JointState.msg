# Joint positions measured by a robot driver (in, optional). command_sequence_number: the
# newest JointCommand_ the robot had been given when measured (0: not known), so that the
# daemon tells how far the robot is from that command, whatever the latency.
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 command_sequence_number
float64[6] position_rad
