# A Sphere with the frame it is expressed in.
std_msgs/Header header
Sphere sphere
