// gafro_ros: gafro's objects in ROS. Conversions to and from messages, tf2, robots from URDF and
// robot_description, joint states, and the inverse-kinematics and primitive-publisher nodes' classes.
#pragma once

#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_node.hpp>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/joint_state.hpp>
#include <gafro_ros/primitive_publisher.hpp>
#include <gafro_ros/robot_description.hpp>
#include <gafro_ros/tf2.hpp>
