# A Point with the frame it is expressed in.
std_msgs/Header header
Point point
