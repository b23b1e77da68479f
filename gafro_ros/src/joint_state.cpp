#include <cmath>
#include <gafro_ros/joint_state.hpp>
#include <stdexcept>
#include <unordered_map>

namespace gafro_ros
{
    Eigen::VectorXd fromJointState(const sensor_msgs::JointState &message, const std::vector<std::string> &joint_names)
    {
        if (message.name.size() != message.position.size())
        {
            throw std::invalid_argument("sensor_msgs/JointState: name[] has " + std::to_string(message.name.size()) + " entries and position[] " +
                                        std::to_string(message.position.size()) + ": expected one position per name");
        }
        std::unordered_map<std::string, std::size_t> index;
        index.reserve(message.name.size());
        for (std::size_t k = 0; k < message.name.size(); ++k)
        {
            if (!index.emplace(message.name[k], k).second)
            {
                throw std::invalid_argument("sensor_msgs/JointState: joint '" + message.name[k] + "' is listed twice");
            }
        }
        Eigen::VectorXd q(static_cast<Eigen::Index>(joint_names.size()));
        for (std::size_t i = 0; i < joint_names.size(); ++i)
        {
            const auto found = index.find(joint_names[i]);
            if (found == index.end())
            {
                std::string present;
                for (std::size_t k = 0; k < message.name.size() && k < 16; ++k)
                {
                    present += (k ? ", '" : "'") + message.name[k] + "'";
                }
                if (message.name.size() > 16)
                {
                    present += ", ...";
                }
                throw std::invalid_argument("sensor_msgs/JointState: no position for joint '" + joint_names[i] + "' (the message has " +
                                            (present.empty() ? std::string("no joints") : present) + ")");
            }
            const double value = message.position[found->second];
            if (!std::isfinite(value))
            {
                throw std::invalid_argument("sensor_msgs/JointState: the position of joint '" + joint_names[i] + "' is " + std::to_string(value) +
                                            ": expected a finite number");
            }
            q(static_cast<Eigen::Index>(i)) = value;
        }
        return q;
    }

    sensor_msgs::JointState toJointState(const std::vector<std::string> &joint_names, const Eigen::Ref<const Eigen::VectorXd> &q)
    {
        if (static_cast<Eigen::Index>(joint_names.size()) != q.size())
        {
            throw std::invalid_argument("toJointState: " + std::to_string(joint_names.size()) + " joint names and " + std::to_string(q.size()) +
                                        " positions");
        }
        sensor_msgs::JointState message;
        message.name = joint_names;
        message.position.assign(q.data(), q.data() + q.size());
        return message;
    }

}  // namespace gafro_ros
