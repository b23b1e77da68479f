# An oriented circle.
# center: metres. normal: unit, the circle's orientation (the right-hand rule around the normal gives
# the direction of travel; normalised on receipt, zero is an error).
# radius: metres. An imaginary circle (negative squared radius r^2 < 0) travels with a negative radius,
# radius = -sqrt(-r^2).
geometry_msgs/Point center
geometry_msgs/Vector3 normal
float64 radius
