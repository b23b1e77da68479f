// The dynamics of a Manipulator: inverse dynamics (RNEA), forward dynamics (ABA) and the mass matrix (CRBA), one state
// or a batch of states (one per row, computed in C++ without the GIL); the partial derivatives of both dynamics and the
// inverse of the mass matrix at one state.
#include "bindings.hpp"
#include "system_interface.hpp"

namespace gafro_python
{
    namespace
    {
        using Self = PyManipulator;

        const gafro::Wrench<double> *toWrench(py::handle wrench, gafro::Wrench<double> &storage)
        {
            if (wrench.is_none())
            {
                return nullptr;
            }
            if (!py::isinstance<gafro::Wrench<double>>(wrench))
            {
                throw py::type_error("end_effector_wrench: expected a Wrench or None, got " + describe(wrench));
            }
            storage = wrench.cast<gafro::Wrench<double>>();
            return &storage;
        }

        /// A batch of dynamics over rows of Q and of two more (n, dof) arrays; `f(q, a, b, n, out)` fills the (n, dof) result.
        template <class F>
        py::array_t<double> dynamicsBatch(const AnyManipulator &m, py::handle q, py::handle a, py::handle b, const char *a_name, const char *b_name,
                                          F f)
        {
            const auto Q = toBatch(q, m.dof(), "Q"), A = toBatch(a, m.dof(), a_name), B = toBatch(b, m.dof(), b_name);
            requireSameRows(Q, "Q", A, a_name);
            requireSameRows(Q, "Q", B, b_name);
            py::array_t<double> out({ Q.shape(0), static_cast<py::ssize_t>(m.dof()) });
            double *o = out.mutable_data();
            {
                py::gil_scoped_release release;
                f(Q.data(), A.data(), B.data(), static_cast<Eigen::Index>(Q.shape(0)), o);
            }
            return out;
        }

        /// computeJointTorques: the manipulator's own RNEA (fixed-size for the shipped robots), or the System's when wrenches
        /// act on named links.
        py::array_t<double> jointTorques(const Self &s, py::object q, py::object dq, py::object ddq, py::object gravity,
                                         py::object end_effector_wrench, py::object wrenches)
        {
            const AnyManipulator &m = *s.impl;
            if (!wrenches.is_none())
            {
                if (!end_effector_wrench.is_none())
                {
                    throw py::value_error("computeJointTorques: give end_effector_wrench or wrenches, not both");
                }
                const auto n = m.dof();
                const Eigen::VectorXd tau = m.system().computeJointTorques(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(ddq, n, "ddq"),
                                                                           toGravity(gravity), toWrenches(wrenches));
                // A new array on either path; here pybind11/eigen.h makes it of the System's result.
                return py::cast(numpyOrder(tau));
            }
            const auto a = jointArgument(m, q, "q"), b = jointArgument(m, dq, "dq"), c = jointArgument(m, ddq, "ddq");
            gafro::Wrench<double> storage;
            const auto *w = toWrench(end_effector_wrench, storage);
            py::array_t<double> out(m.dof());
            m.torques(a.data(), b.data(), c.data(), toGravity(gravity), w, out.mutable_data());
            return out;
        }

        /// computeJointAccelerations: the manipulator's own ABA, or the System's when wrenches act on named links.
        py::array_t<double> jointAccelerations(const Self &s, py::object q, py::object dq, py::object tau, py::object gravity,
                                               py::object end_effector_wrench, py::object wrenches)
        {
            const AnyManipulator &m = *s.impl;
            if (!wrenches.is_none())
            {
                if (!end_effector_wrench.is_none())
                {
                    throw py::value_error("computeJointAccelerations: give end_effector_wrench or wrenches, not both");
                }
                const auto n = m.dof();
                const Eigen::VectorXd ddq = m.system().computeJointAccelerations(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"),
                                                                                 toVectorX(tau, n, "tau"), toGravity(gravity), toWrenches(wrenches));
                // A new array on either path; here pybind11/eigen.h makes it of the System's result.
                return py::cast(numpyOrder(ddq));
            }
            const auto a = jointArgument(m, q, "q"), b = jointArgument(m, dq, "dq"), c = jointArgument(m, tau, "tau");
            gafro::Wrench<double> storage;
            const auto *w = toWrench(end_effector_wrench, storage);
            py::array_t<double> out(m.dof());
            m.accelerations(a.data(), b.data(), c.data(), toGravity(gravity), w, out.mutable_data());
            return out;
        }

        /// computeJointTorquesDerivatives: the manipulator's own recursion (fixed-size for the shipped robots), or the System's
        /// when wrenches act on named links. (tau, dtau_dq, dtau_dv).
        py::tuple jointTorquesDerivatives(const Self &s, py::object q, py::object dq, py::object ddq, py::object gravity,
                                          py::object end_effector_wrench, py::object wrenches)
        {
            const AnyManipulator &m = *s.impl;
            if (!wrenches.is_none())
            {
                if (!end_effector_wrench.is_none())
                {
                    throw py::value_error("computeJointTorquesDerivatives: give end_effector_wrench or wrenches, not both");
                }
                const auto n = m.dof();
                const auto d = m.system().computeJointTorquesDerivatives(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(ddq, n, "ddq"),
                                                                         toGravity(gravity), toWrenches(wrenches));
                return py::make_tuple(numpyOrder(d.tau), numpyOrder(d.dq), numpyOrder(d.dv));
            }
            const auto a = jointArgument(m, q, "q"), b = jointArgument(m, dq, "dq"), c = jointArgument(m, ddq, "ddq");
            gafro::Wrench<double> storage;
            const auto *w = toWrench(end_effector_wrench, storage);
            const auto n = static_cast<py::ssize_t>(m.dof());
            py::array_t<double> tau(n);
            auto dtau_dq = matrixResult(n, n), dtau_dv = matrixResult(n, n);
            m.torquesDerivatives(a.data(), b.data(), c.data(), toGravity(gravity), w, tau.mutable_data(), dtau_dq.mutable_data(),
                                 dtau_dv.mutable_data());
            return py::make_tuple(tau, dtau_dq, dtau_dv);
        }

        /// computeJointAccelerationsDerivatives: the manipulator's own, or the System's when wrenches act on named links.
        /// (ddq, dddq_dq, dddq_dv, dddq_dtau).
        py::tuple jointAccelerationsDerivatives(const Self &s, py::object q, py::object dq, py::object tau, py::object gravity,
                                                py::object end_effector_wrench, py::object wrenches)
        {
            const AnyManipulator &m = *s.impl;
            if (!wrenches.is_none())
            {
                if (!end_effector_wrench.is_none())
                {
                    throw py::value_error("computeJointAccelerationsDerivatives: give end_effector_wrench or wrenches, not both");
                }
                const auto n = m.dof();
                const auto d = m.system().computeJointAccelerationsDerivatives(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(tau, n, "tau"),
                                                                               toGravity(gravity), toWrenches(wrenches));
                return py::make_tuple(numpyOrder(d.ddq), numpyOrder(d.dq), numpyOrder(d.dv), numpyOrder(d.dtau));
            }
            const auto a = jointArgument(m, q, "q"), b = jointArgument(m, dq, "dq"), c = jointArgument(m, tau, "tau");
            gafro::Wrench<double> storage;
            const auto *w = toWrench(end_effector_wrench, storage);
            const auto n = static_cast<py::ssize_t>(m.dof());
            py::array_t<double> ddq(n);
            auto dddq_dq = matrixResult(n, n), dddq_dv = matrixResult(n, n), dddq_dtau = matrixResult(n, n);
            m.accelerationsDerivatives(a.data(), b.data(), c.data(), toGravity(gravity), w, ddq.mutable_data(), dddq_dq.mutable_data(),
                                       dddq_dv.mutable_data(), dddq_dtau.mutable_data());
            return py::make_tuple(ddq, dddq_dq, dddq_dv, dddq_dtau);
        }

        /// One state: computeJointTorques, computeJointAccelerations, getMassMatrix.
        void defineDynamics(py::class_<Self> &cls)
        {
            cls.def("computeJointTorques", &jointTorques, py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("gravity") = py::none(),
                    py::arg("end_effector_wrench") = py::none(), py::arg("wrenches") = py::none(),
                    "Inverse dynamics (RNEA): the joint torques, shape (dof,). q, dq, ddq: joint positions, velocities, accelerations, shape "
                    "(dof,); gravity: shape (3,) in the root frame (m/s^2), None for (0, 0, -9.81); end_effector_wrench: a Wrench the "
                    "environment applies to the end effector (in its frame, about its origin), or wrenches: {link name: Wrench} on named links "
                    "(each in its link frame); not both.");
            cls.def("computeJointAccelerations", &jointAccelerations, py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("gravity") = py::none(),
                    py::arg("end_effector_wrench") = py::none(), py::arg("wrenches") = py::none(),
                    "Forward dynamics (articulated-body algorithm): the joint accelerations, shape (dof,). q, dq, tau (joint torques): shape "
                    "(dof,); gravity, end_effector_wrench and wrenches as for computeJointTorques.");
            cls.def(
              "getMassMatrix",
              [](const Self &s, py::object q) {
                  const auto a = jointArgument(*s.impl, q, "q");
                  auto out = matrixResult(s.impl->dof(), s.impl->dof());
                  s.impl->massMatrix(a.data(), out.mutable_data());
                  return out;
              },
              py::arg("q"), "The joint-space inertia matrix (CRBA), shape (dof, dof). q: joint positions, shape (dof,).");
        }

        /// The derivatives of one state: computeJointTorquesDerivatives, computeJointAccelerationsDerivatives, computeMinverse.
        void defineDynamicsDerivatives(py::class_<Self> &cls)
        {
            cls.def("computeJointTorquesDerivatives", &jointTorquesDerivatives, py::arg("q"), py::arg("dq"), py::arg("ddq"),
                    py::arg("gravity") = py::none(), py::arg("end_effector_wrench") = py::none(), py::arg("wrenches") = py::none(),
                    "(tau, dtau_dq, dtau_dv): the torques of computeJointTorques, shape (dof,), and their analytic partial derivatives "
                    "d tau / dq and d tau / d(dq), shape (dof, dof) each (row k, column j: d tau_k / d q_j); d tau / d ddq is "
                    "getMassMatrix(q). Arguments as for computeJointTorques; a wrench stays fixed in its link frame as q changes.");
            cls.def("computeJointAccelerationsDerivatives", &jointAccelerationsDerivatives, py::arg("q"), py::arg("dq"), py::arg("tau"),
                    py::arg("gravity") = py::none(), py::arg("end_effector_wrench") = py::none(), py::arg("wrenches") = py::none(),
                    "(ddq, dddq_dq, dddq_dv, dddq_dtau): the accelerations of computeJointAccelerations, shape (dof,), and their partial "
                    "derivatives d ddq / dq, d ddq / d(dq) and d ddq / d tau (which is computeMinverse(q)), shape (dof, dof) each. "
                    "Arguments as for computeJointAccelerations; SingularMassMatrixError as it raises.");
            cls.def(
              "computeMinverse",
              [](const Self &s, py::object q) {
                  const auto a = jointArgument(*s.impl, q, "q");
                  auto out = matrixResult(s.impl->dof(), s.impl->dof());
                  s.impl->massMatrixInverse(a.data(), out.mutable_data());
                  return out;
              },
              py::arg("q"),
              "The inverse of the mass matrix, M(q)^-1, shape (dof, dof), by the articulated-body recursion (M is not formed). q: "
              "joint positions, shape (dof,). SingularMassMatrixError as computeJointAccelerations raises.");
        }

        /// Batches: one row of Q (DQ, DDQ, TAU) per sample.
        void defineDynamicsBatches(py::class_<Self> &cls)
        {
            cls.def(
              "computeJointTorquesBatch",
              [](const Self &s, py::object q, py::object dq, py::object ddq, py::object gravity) {
                  const AnyManipulator &m = *s.impl;
                  const Eigen::Vector3d g = toGravity(gravity);
                  return dynamicsBatch(
                    m, q, dq, ddq, "DQ", "DDQ",
                    [&m, &g](const double *Q, const double *A, const double *B, Eigen::Index n, double *o) { m.torquesBatch(Q, A, B, n, g, o); });
              },
              py::arg("Q"), py::arg("DQ"), py::arg("DDQ"), py::arg("gravity") = py::none(),
              "RNEA for each row of Q, DQ, DDQ (shape (n, dof) each), without end-effector wrench: the torques, shape (n, dof). gravity: "
              "shape (3,), None for (0, 0, -9.81).");
            cls.def(
              "computeJointAccelerationsBatch",
              [](const Self &s, py::object q, py::object dq, py::object tau, py::object gravity) {
                  const AnyManipulator &m = *s.impl;
                  const Eigen::Vector3d g = toGravity(gravity);
                  return dynamicsBatch(m, q, dq, tau, "DQ", "TAU",
                                       [&m, &g](const double *Q, const double *A, const double *B, Eigen::Index n, double *o) {
                                           m.accelerationsBatch(Q, A, B, n, g, o);
                                       });
              },
              py::arg("Q"), py::arg("DQ"), py::arg("TAU"), py::arg("gravity") = py::none(),
              "ABA for each row of Q, DQ, TAU (shape (n, dof) each), without end-effector wrench: the accelerations, shape (n, dof). "
              "gravity: shape (3,), None for (0, 0, -9.81).");
            cls.def(
              "getMassMatrixBatch",
              [](const Self &s, py::object q) {
                  const AnyManipulator &m = *s.impl;
                  return manipulatorBatch(m, q, { m.dof(), m.dof() }, [&m](const double *Q, Eigen::Index n, double *o) { m.massMatrices(Q, n, o); });
              },
              py::arg("Q"), "getMassMatrix for each row of Q (shape (n, dof)): shape (n, dof, dof).");
        }
    }  // namespace

    void bindManipulatorDynamics(py::class_<PyManipulator> &manipulator)
    {
        defineDynamics(manipulator);
        defineDynamicsDerivatives(manipulator);
        defineDynamicsBatches(manipulator);
    }

}  // namespace gafro_python
