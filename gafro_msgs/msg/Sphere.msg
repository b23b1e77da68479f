# A sphere. center: metres. radius: metres. An imaginary sphere (negative squared radius r^2 < 0)
# travels with a negative radius, radius = -sqrt(-r^2).
geometry_msgs/Point center
float64 radius
