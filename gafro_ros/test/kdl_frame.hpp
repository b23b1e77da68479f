// A KDL frame as an Eigen isometry, for tests that check gafro_ros against Orocos KDL.
#pragma once

#include <Eigen/Geometry>
#include <geometry_msgs/Pose.h>
#include <kdl/frames.hpp>

namespace gafro_ros_test
{
    inline Eigen::Isometry3d toIsometry(const KDL::Frame &f)
    {
        Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r)
        {
            for (int c = 0; c < 3; ++c)
            {
                x.linear()(r, c) = f.M(r, c);
            }
            x.translation()(r) = f.p(r);
        }
        return x;
    }

    /// An isometry as a geometry_msgs/Pose, written out with Eigen only (no gafro_ros conversion under test).
    inline geometry_msgs::Pose poseMsg(const Eigen::Isometry3d &x)
    {
        geometry_msgs::Pose p;
        p.position.x = x.translation().x();
        p.position.y = x.translation().y();
        p.position.z = x.translation().z();
        const Eigen::Quaterniond r(x.linear());
        p.orientation.x = r.x();
        p.orientation.y = r.y();
        p.orientation.z = r.z();
        p.orientation.w = r.w();
        return p;
    }
}  // namespace gafro_ros_test
