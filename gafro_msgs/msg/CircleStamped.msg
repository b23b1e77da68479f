# A Circle with the frame it is expressed in.
std_msgs/Header header
Circle circle
