// The kinematics of a Manipulator: ReferenceFrame, the poses of the end effector and of the joints, and the Jacobians,
// one configuration or a batch of configurations (one per row, computed in C++ without the GIL).
#include "bindings.hpp"
#include "system_interface.hpp"

namespace gafro_python
{
    namespace
    {
        using Self = PyManipulator;

        /// The geometric Jacobian at q in `frame`, shape (6, dof).
        py::array_t<double> jacobianOf(const AnyManipulator &m, py::handle q, gafro::ReferenceFrame frame)
        {
            const auto a = jointArgument(m, q, "q");
            auto out = matrixResult(6, m.dof());
            m.jacobian(a.data(), frame, out.mutable_data());
            return out;
        }

        /// The geometric Jacobians at the rows of Q in `frame`, shape (n, 6, dof).
        py::array_t<double> jacobiansOf(const AnyManipulator &m, py::handle q, gafro::ReferenceFrame frame)
        {
            return manipulatorBatch(m, q, { 6, m.dof() }, [&m, frame](const double *Q, Eigen::Index n, double *o) { m.jacobians(Q, n, frame, o); });
        }

        /// ReferenceFrame: the frames a Jacobian's twists are expressed in.
        void bindReferenceFrame(py::module_ &m)
        {
            py::enum_<gafro::ReferenceFrame>(m, "ReferenceFrame", "The frame a Jacobian's twists are expressed in.")
              .value("world", gafro::ReferenceFrame::world, "The root frame (the spatial Jacobian).")
              .value("local", gafro::ReferenceFrame::local, "The end-effector frame (the body Jacobian).")
              .value("local_world_aligned", gafro::ReferenceFrame::local_world_aligned, "The end-effector origin with the root's axes.");
        }

        /// One configuration: the poses and the Jacobians.
        void defineKinematics(py::class_<Self> &cls)
        {
            cls.def(
              "getEEMotor",
              [](const Self &s, py::object q) {
                  const auto a = jointArgument(*s.impl, q, "q");
                  return s.impl->eeMotor(a.data());
              },
              py::arg("q"),
              "The pose (a Motor) of the end-effector frame (the child link of the end-effector joint) in the root frame. q: joint "
              "positions, shape (dof,) (radians, metres for prismatic joints).");
            cls.def(
              "getJointMotor",
              [](const Self &s, int i, py::object q) {
                  const auto a = jointArgument(*s.impl, q, "q");
                  return s.impl->jointMotor(i, a.data());
              },
              py::arg("i"), py::arg("q"),
              "The pose (a Motor) of the frame of moving joint i (its child link frame) in the root frame; ValueError for i outside [0, "
              "dof). q: joint positions, shape (dof,).");
            cls.def(
              "getJacobian", [](const Self &s, py::object q, gafro::ReferenceFrame frame) { return jacobianOf(*s.impl, q, frame); }, py::arg("q"),
              py::arg("frame"),
              "The geometric Jacobian of the end effector, shape (6, dof): J dq is its twist, rows e12, e13, e23 (the angular velocity "
              "as ScrewLayout stores it) and e1i, e2i, e3i (a linear velocity), expressed in `frame` (a ReferenceFrame). q: joint "
              "positions, shape (dof,).");
            cls.def(
              "getEEGeometricJacobian", [](const Self &s, py::object q) { return jacobianOf(*s.impl, q, gafro::ReferenceFrame::world); },
              py::arg("q"), "getJacobian(q, ReferenceFrame.world), shape (6, dof): column i is the unit screw L_i = M_i B_i ~M_i of joint i.");
            cls.def(
              "getEEFrameJacobian", [](const Self &s, py::object q) { return jacobianOf(*s.impl, q, gafro::ReferenceFrame::local); }, py::arg("q"),
              "getJacobian(q, ReferenceFrame.local), shape (6, dof): columns ~M_ee L_i M_ee.");
            cls.def(
              "getEEAnalyticJacobian",
              [](const Self &s, py::object q) {
                  const auto a = jointArgument(*s.impl, q, "q");
                  auto out = matrixResult(8, s.impl->dof());
                  s.impl->analyticJacobian(a.data(), out.mutable_data());
                  return out;
              },
              py::arg("q"),
              "d(end-effector motor coefficients)/dq, rows in Motor.bladeList() order: shape (8, dof). q: joint positions, shape (dof,).");
        }

        /// Batches: one row of Q per configuration.
        void defineKinematicsBatches(py::class_<Self> &cls)
        {
            cls.def(
              "getEEMotorBatch",
              [](const Self &s, py::object q) {
                  const AnyManipulator &m = *s.impl;
                  return manipulatorBatch(m, q, { 4, 4 }, [&m](const double *Q, Eigen::Index n, double *o) { m.eeMotors(Q, n, o); });
              },
              py::arg("Q"), "The end-effector poses for each row of Q (joint positions, shape (n, dof)) as homogeneous matrices: shape (n, 4, 4).");
            cls.def(
              "getEEMotorCoefficientsBatch",
              [](const Self &s, py::object q) {
                  const AnyManipulator &m = *s.impl;
                  return manipulatorBatch(m, q, { 8 }, [&m](const double *Q, Eigen::Index n, double *o) { m.eeMotorCoefficients(Q, n, o); });
              },
              py::arg("Q"),
              "The end-effector motors for each row of Q (joint positions, shape (n, dof)) as coefficients in Motor.bladeList() order: "
              "shape (n, 8).");
            cls.def(
              "getJacobianBatch", [](const Self &s, py::object q, gafro::ReferenceFrame frame) { return jacobiansOf(*s.impl, q, frame); },
              py::arg("Q"), py::arg("frame"), "getJacobian(q, frame) for each row q of Q (shape (n, dof)): shape (n, 6, dof).");
            cls.def(
              "getEEGeometricJacobianBatch", [](const Self &s, py::object q) { return jacobiansOf(*s.impl, q, gafro::ReferenceFrame::world); },
              py::arg("Q"), "getEEGeometricJacobian for each row of Q (shape (n, dof)): shape (n, 6, dof).");
            cls.def(
              "getEEFrameJacobianBatch", [](const Self &s, py::object q) { return jacobiansOf(*s.impl, q, gafro::ReferenceFrame::local); },
              py::arg("Q"), "getEEFrameJacobian for each row of Q (shape (n, dof)): shape (n, 6, dof).");
            cls.def(
              "getEEAnalyticJacobianBatch",
              [](const Self &s, py::object q) {
                  const AnyManipulator &m = *s.impl;
                  return manipulatorBatch(m, q, { 8, m.dof() }, [&m](const double *Q, Eigen::Index n, double *o) { m.analyticJacobians(Q, n, o); });
              },
              py::arg("Q"), "getEEAnalyticJacobian for each row of Q (shape (n, dof)): shape (n, 8, dof).");
        }
    }  // namespace

    void bindManipulatorKinematics(py::module_ &m, py::class_<PyManipulator> &manipulator)
    {
        bindReferenceFrame(m);
        defineKinematics(manipulator);
        defineKinematicsBatches(manipulator);
    }

}  // namespace gafro_python
