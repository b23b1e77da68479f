// Orocos KDL's Levenberg-Marquardt inverse kinematics (ChainIkSolverPos_LMA) for the IK benchmark, in its
// own translation unit built without -march=native (see robot_benchmark_peers.hpp). Plain arrays only.
#pragma once

#include <array>
#include <string>

namespace peers
{
    struct KdlIkResult
    {
        std::array<double, 7> q;
        int code;  // KDL's return code: >= 0 success
        double microseconds;
    };

    /// Solves for the 4x4 row-major target pose from q0 (KDL's defaults but the tolerance eps = 1e-12).
    KdlIkResult solveKdl(const std::string &urdf, const std::array<double, 16> &target, const std::array<double, 7> &q0);

    /// Forward kinematics with KDL (row-major 4x4), to check KDL's own solutions.
    std::array<double, 16> kdlPose(const std::string &urdf, const std::array<double, 7> &q);
}  // namespace peers
