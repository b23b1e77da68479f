// A KDL frame as an Eigen isometry, for tests that check gafro_ros against Orocos KDL.
#pragma once

#include <Eigen/Geometry>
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
}  // namespace gafro_ros_test
