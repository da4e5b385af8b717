# An operator's request (in): 1 start, 2 pause, 3 resume, 4 abort, 5 reset.
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 sequence_number
uint8 action
