# A conformal point, by its Euclidean position (metres).
geometry_msgs/Point position
