// Seeded random configurations of any robot, for the suites that sample robots' states.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <gafro/robot/System.hpp>
#include <numbers>
#include <random>

namespace gafro::test
{
    /// Uniform within the limits of each independent joint; [-pi, pi] (or [-1, 1] m) where a limit is infinite.
    inline Eigen::VectorXd randomConfiguration(const System<double> &system, std::mt19937 &rng)
    {
        Eigen::VectorXd q(system.getDoF());
        for (int i = 0; i < system.getDoF(); ++i)
        {
            const Joint<double> &j = system.getJoint(system.getJointNames()[static_cast<std::size_t>(i)]);
            const double span = j.getType() == JointType::prismatic ? 1.0 : std::numbers::pi;
            const double lower = std::isfinite(j.getLimits().lower) ? j.getLimits().lower : -span;
            const double upper = std::isfinite(j.getLimits().upper) ? j.getLimits().upper : span;
            q(i) = std::uniform_real_distribution<double>(lower, upper)(rng);
        }
        return q;
    }
}  // namespace gafro::test
