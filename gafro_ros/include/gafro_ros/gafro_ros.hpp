// gafro_ros: gafro's objects in ROS. The conversions library (gafro_ros_conversions): conversions to and from messages,
// Primitives as lists of gafro_ros::Primitive, tf2, robots from URDF and robot_description, joint states, robots as rviz
// markers. Over it, the inverse-kinematics solver and node's classes with what the nodes share
// (gafro_ros_inverse_kinematics), optimal control and its node's class over that (gafro_ros_optimal_control), and the
// primitive publisher's (gafro_ros_primitive_publisher).
#pragma once

#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_node.hpp>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/marker_controls.hpp>
#include <gafro_ros/node_parameters.hpp>
#include <gafro_ros/optimal_control.hpp>
#include <gafro_ros/optimal_control_node.hpp>
#include <gafro_ros/primitive_publisher.hpp>
#include <gafro_ros/primitives.hpp>
#include <gafro_ros/reach_request.hpp>
#include <gafro_ros/robot_description.hpp>
#include <gafro_ros/robot_markers.hpp>
#include <gafro_ros/tf2.hpp>
