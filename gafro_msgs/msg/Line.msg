# An oriented line.
# point: the line's point closest to the origin (metres).
# direction: unit, the line's orientation (a non-unit direction is normalised on receipt; zero is an error).
geometry_msgs/Point point
geometry_msgs/Vector3 direction
