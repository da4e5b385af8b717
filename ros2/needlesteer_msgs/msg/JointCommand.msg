# The robot command of every control cycle (out). state: the daemon's state (Status_);
# setpoint_sequence_number: that of the newest setpoint the cycle used.
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 sequence_number
uint32 setpoint_sequence_number
uint8 state
float64[6] position_rad
float64[6] velocity_rad_s
