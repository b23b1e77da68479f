# An oriented plane: the points x with normal . x = distance.
# normal: unit (normalised on receipt, zero is an error). distance: signed, metres.
geometry_msgs/Vector3 normal
float64 distance
