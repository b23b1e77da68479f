cmake_minimum_required(VERSION 3.16)
project(gafro_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs trajectory_msgs)

add_message_files(FILES
  Point.msg PointStamped.msg
  PointPair.msg PointPairStamped.msg
  Line.msg LineStamped.msg
  Circle.msg CircleStamped.msg
  Plane.msg PlaneStamped.msg
  Sphere.msg SphereStamped.msg
  Multivector.msg MultivectorStamped.msg
  Primitives.msg PrimitivesStamped.msg)
# PlanReachingMotion answers a trajectory_msgs/JointTrajectory.
add_service_files(FILES SolveInverseKinematics.srv ReachPrimitive.srv PlanReachingMotion.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs trajectory_msgs)

# Every package that finds gafro_msgs gets the extras: ROS message headers usable from C++20.
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs trajectory_msgs CFG_EXTRAS gafro_msgs-extras.cmake)
