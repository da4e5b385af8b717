# The tracked gel markers' positions (in, optional), in W, x y z each: the first `count`
# of the 8, in the order of the scenario's gel.markers_m. stamp as in TipMeasurement_.
# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: edit the IDL.
builtin_interfaces/Time stamp
uint32 sequence_number
uint32 count
float64[24] positions_w_m
