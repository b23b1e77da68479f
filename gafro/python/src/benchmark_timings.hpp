// The C++ side of the bindings' benchmark (the extension gafro._gafro_benchmark, which the shipped module gafro._gafro
// does not contain): plain C++ loops, without Python, virtual calls or array conversions, each timed `repeats` times;
// every function returns the best time per sample in ns. No pybind11 here: the loops build with the computations' flags.
#pragma once

#include <Eigen/Core>

namespace gafro_python
{
    /// A chain of `count` products motor * motor.
    double benchmarkMotorProduct(int count, int repeats);

    /// getEEMotor of the Panda over the n joint vectors at q (n x 7, row-major), and toTransformationMatrix when
    /// `matrices`.
    double benchmarkFrankaForwardKinematics(const double *q, Eigen::Index n, int repeats, bool matrices);

    /// computeJointTorques of the Panda over n joint states (q, dq, ddq: n x 7 each, row-major).
    double benchmarkFrankaInverseDynamics(const double *q, const double *dq, const double *ddq, Eigen::Index n, int repeats);

}  // namespace gafro_python
