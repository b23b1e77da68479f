# A Line with the frame it is expressed in.
std_msgs/Header header
Line line
