# A PointPair with the frame it is expressed in.
std_msgs/Header header
PointPair point_pair
