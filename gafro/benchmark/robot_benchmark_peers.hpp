// The peers of the robot benchmark, Orocos KDL and MuJoCo, in a translation unit of their own: it is
// compiled without -march=native, since Debian's prebuilt KDL crashes in its destructors when the calling
// code is (Eigen alignment mismatch). Only plain arrays cross to the gafro side.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace peers
{
    using Joints = std::array<double, 7>;

    struct Samples
    {
        std::vector<Joints> q, dq, ddq, tau;
    };

    /// Registers the KDL and MuJoCo benchmarks (names kdl/<algorithm>, mujoco/<algorithm>) on the samples.
    void registerBenchmarks(const Samples &samples, const std::string &urdf);

    struct Reference
    {
        Joints kdl_tau, mujoco_tau;
        std::array<double, 49> kdl_mass, mujoco_mass;  // row-major
    };

    /// RNEA and mass matrix of both peers on one state.
    Reference reference(const Joints &q, const Joints &dq, const Joints &ddq, const std::string &urdf);
}  // namespace peers
