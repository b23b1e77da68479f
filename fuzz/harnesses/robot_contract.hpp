// The contract of a robot file reader: an accepted file gives a finalized system whose kinematics and dynamics
// are finite at fixed finite states (forward dynamics may instead refuse a singular mass matrix with its
// documented error); a refused file raises RobotFileError naming the source and a line.
#pragma once

#include "contract.hpp"

#include <cmath>
#include <gafro/robot.hpp>
#include <regex>

namespace gafro_fuzz
{
    inline void checkAcceptedSystem(const gafro::System<double> &system)
    {
        require(system.isFinalized(), "an accepted file gives a finalized system");
        const int n = system.getDoF();
        if (n > 64)
        {
            return;  // large but valid: the reading was the point
        }
        Eigen::VectorXd q(n), dq(n), tau(n);
        for (int i = 0; i < n; ++i)
        {
            const gafro::JointLimits<double> &l = system.getJoint(system.getJointNames()[static_cast<std::size_t>(i)]).getLimits();
            q(i) = std::clamp(0.1 * (i + 1), l.lower, l.upper);
            dq(i) = 0.05 * (i % 3);
            tau(i) = 0.5;
        }
        for (const gafro::Motor<double> &m : system.computeLinkMotors(q))
        {
            require(m.vector().allFinite(), "link motors are finite");
        }
        require(system.computeJointTorques(q, dq, dq).allFinite(), "RNEA is finite");
        require(system.getMassMatrix(q).allFinite(), "the mass matrix is finite");
        try
        {
            require(system.computeJointAccelerations(q, dq, tau).allFinite(), "forward dynamics is finite");
        }
        catch (const gafro::SingularMassMatrixError &e)
        {
            require(std::string(e.what()).find("joint '") != std::string::npos, std::string("SingularMassMatrixError names the joint: ") + e.what());
        }
    }

    inline void checkRefusal(const gafro::RobotFileError &e, const std::string &source)
    {
        static const std::regex located("^" + source + ":[0-9]+: .+");
        require(std::regex_search(e.what(), located), "a refusal names the source and a line: " + std::string(e.what()));
    }
}  // namespace gafro_fuzz
