# A Multivector with the frame it is expressed in.
std_msgs/Header header
Multivector multivector
