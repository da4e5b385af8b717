# The tip's error of every control cycle (out): e = t - n (paper eq. 13) and its parts.
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 sequence_number
float64[3] error_w_m
float64 error_norm_m
float64 theta1_rad
float64 theta2_rad
float64 blend_weight
float64 insertion_depth_m
float64 progress
float64[3] tip_w_m
float64[3] target_w_m
