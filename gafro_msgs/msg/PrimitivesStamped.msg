# A scene of primitives with the frame it is expressed in.
std_msgs/Header header
Primitives primitives
