# The plant (ARCHITECTURE.md section 5b): a simulated robot cell with its own scenario, a robot
# driver and sensors, for `needlesteer run --plant` and `needlesteer plant`. Above runtime/ (it
# runs an insertion session), below ipc/: no DDS here.
needlesteer_library(needlesteer_plant
  SOURCES sensor_noise.cpp plant.cpp
  PUBLIC needlesteer_runtime needlesteer_config needlesteer_inverse Eigen3::Eigen)
