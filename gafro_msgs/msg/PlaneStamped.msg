# A Plane with the frame it is expressed in.
std_msgs/Header header
Plane plane
