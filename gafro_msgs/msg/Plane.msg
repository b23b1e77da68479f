# An oriented plane: the points x with normal . x = distance.
# normal: any non-zero length (the plane is the same as (normal, distance) / |normal|; zero is an error).
# distance: signed, metres (along the unit normal when the normal is unit).
geometry_msgs/Vector3 normal
float64 distance
