// sensor_msgs/JointState <-> a manipulator's joint vector, by joint name.
#pragma once

#include <Eigen/Core>
#include <sensor_msgs/JointState.h>
#include <string>
#include <vector>

namespace gafro_ros
{
    /// The positions of `joint_names`, in that order, from a JointState in any order; joints the message
    /// has and the list does not are ignored. Throws std::invalid_argument for a joint of the list the
    /// message does not have (naming it and what the message has), a name listed twice, a name/position
    /// length mismatch, or a non-finite position (naming the joint).
    Eigen::VectorXd fromJointState(const sensor_msgs::JointState &message, const std::vector<std::string> &joint_names);

    /// The same into a fixed-size vector; throws std::invalid_argument when `joint_names` has not N entries.
    template <int N>
    void fromJointState(const sensor_msgs::JointState &message, const std::vector<std::string> &joint_names, Eigen::Matrix<double, N, 1> &q)
    {
        if (static_cast<int>(joint_names.size()) != N)
        {
            throw std::invalid_argument("fromJointState: " + std::to_string(joint_names.size()) + " joint names for a vector of " +
                                        std::to_string(N));
        }
        q = fromJointState(message, joint_names);
    }

    /// A JointState with `joint_names` and the positions `q` (velocities and efforts empty).
    sensor_msgs::JointState toJointState(const std::vector<std::string> &joint_names, const Eigen::Ref<const Eigen::VectorXd> &q);

}  // namespace gafro_ros
