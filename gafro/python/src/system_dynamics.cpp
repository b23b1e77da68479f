// The dynamics of a System of any number of joints (dynamic-size vectors): inverse and forward dynamics and the mass
// matrix, one state or a batch of states (one per row, computed without the GIL); the partial derivatives of both
// dynamics and the inverse of the mass matrix at one state.
#include "bindings.hpp"
#include "system_interface.hpp"

namespace gafro_python
{
    namespace
    {
        using System = gafro::System<double>;

        /// A batch of dynamic-size calls of a System: rows of q, a second and a third argument, one result row each.
        template <class F>
        py::array_t<double> systemBatch(const System &system, py::handle q, py::handle a, py::handle b, const char *a_name, const char *b_name, F f)
        {
            const auto dof = static_cast<py::ssize_t>(system.getDoF());
            const auto Q = toBatch(q, dof, "Q"), A = toBatch(a, dof, a_name), B = toBatch(b, dof, b_name);
            requireSameRows(Q, "Q", A, a_name);
            requireSameRows(Q, "Q", B, b_name);
            const py::ssize_t n = Q.shape(0);
            py::array_t<double> out({ n, dof });
            double *o = out.mutable_data();
            {
                py::gil_scoped_release release;
                for (py::ssize_t k = 0; k < n; ++k)
                {
                    using Map = Eigen::Map<const Eigen::VectorXd>;
                    Eigen::Map<Eigen::VectorXd>(o + k * dof, dof) = f(Map(Q.data() + k * dof, dof), Map(A.data() + k * dof, dof),
                                                                      Map(B.data() + k * dof, dof));
                }
            }
            return out;
        }

        /// One state: computeJointTorques, computeJointAccelerations, getMassMatrix.
        void defineDynamics(py::class_<System> &system)
        {
            system.def(
              "computeJointTorques",
              [](const System &s, py::object q, py::object dq, py::object ddq, py::object gravity, py::object wrenches) {
                  const auto n = s.getDoF();
                  return numpyOrder(s.computeJointTorques(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(ddq, n, "ddq"), toGravity(gravity),
                                                          toWrenches(wrenches)));
              },
              py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("gravity") = py::none(), py::arg("wrenches") = py::none(),
              "Inverse dynamics (RNEA): the joint torques, shape (dof,). q (radians or metres), dq, ddq: shape (dof,); gravity: shape (3,) "
              "in the root frame (m/s^2), None for (0, 0, -9.81); wrenches: None or {link name: Wrench} applied by the environment, each "
              "in its link frame about the link origin.");
            system.def(
              "computeJointAccelerations",
              [](const System &s, py::object q, py::object dq, py::object tau, py::object gravity, py::object wrenches) {
                  const auto n = s.getDoF();
                  return numpyOrder(s.computeJointAccelerations(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(tau, n, "tau"),
                                                                toGravity(gravity), toWrenches(wrenches)));
              },
              py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("gravity") = py::none(), py::arg("wrenches") = py::none(),
              "Forward dynamics (articulated-body algorithm): the joint accelerations, shape (dof,). q, dq, tau: shape (dof,); gravity "
              "and wrenches as for computeJointTorques. SingularMassMatrixError when a joint moves a body without inertia.");
            system.def(
              "getMassMatrix", [](const System &s, py::object q) { return numpyOrder(s.getMassMatrix(toVectorX(q, s.getDoF(), "q"))); }, py::arg("q"),
              "The joint-space inertia matrix (CRBA), shape (dof, dof). q: joint positions, shape (dof,).");
        }

        /// The derivatives of one state: computeJointTorquesDerivatives, computeJointAccelerationsDerivatives, computeMinverse.
        void defineDynamicsDerivatives(py::class_<System> &system)
        {
            system.def(
              "computeJointTorquesDerivatives",
              [](const System &s, py::object q, py::object dq, py::object ddq, py::object gravity, py::object wrenches) {
                  const auto n = s.getDoF();
                  const auto d = s.computeJointTorquesDerivatives(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(ddq, n, "ddq"),
                                                                  toGravity(gravity), toWrenches(wrenches));
                  return py::make_tuple(numpyOrder(d.tau), numpyOrder(d.dq), numpyOrder(d.dv));
              },
              py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("gravity") = py::none(), py::arg("wrenches") = py::none(),
              "(tau, dtau_dq, dtau_dv): the torques of computeJointTorques, shape (dof,), and their analytic partial derivatives d tau / "
              "dq and d tau / d(dq), shape (dof, dof) each (row k, column j: d tau_k / d q_j); d tau / d ddq is getMassMatrix(q). "
              "Arguments as for computeJointTorques; each wrench stays fixed in its link frame as q changes. With followers, the "
              "derivatives are in the independent coordinates.");
            system.def(
              "computeJointAccelerationsDerivatives",
              [](const System &s, py::object q, py::object dq, py::object tau, py::object gravity, py::object wrenches) {
                  const auto n = s.getDoF();
                  const auto d = s.computeJointAccelerationsDerivatives(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(tau, n, "tau"),
                                                                        toGravity(gravity), toWrenches(wrenches));
                  return py::make_tuple(numpyOrder(d.ddq), numpyOrder(d.dq), numpyOrder(d.dv), numpyOrder(d.dtau));
              },
              py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("gravity") = py::none(), py::arg("wrenches") = py::none(),
              "(ddq, dddq_dq, dddq_dv, dddq_dtau): the accelerations of computeJointAccelerations, shape (dof,), and their partial "
              "derivatives d ddq / dq, d ddq / d(dq) and d ddq / d tau (which is computeMinverse(q)), shape (dof, dof) each. Arguments "
              "as for computeJointAccelerations; SingularMassMatrixError as it raises.");
            system.def(
              "computeMinverse", [](const System &s, py::object q) { return numpyOrder(s.computeMinverse(toVectorX(q, s.getDoF(), "q"))); },
              py::arg("q"),
              "The inverse of the mass matrix, M(q)^-1, shape (dof, dof), by the articulated-body recursion (with followers, of the "
              "independent coordinates' G^T M G). q: joint positions, shape (dof,). SingularMassMatrixError as computeJointAccelerations "
              "raises.");
        }

        /// Batches of states, one per row of (n, dof) arrays.
        void defineDynamicsBatches(py::class_<System> &system)
        {
            system.def(
              "computeJointTorquesBatch",
              [](const System &s, py::object Q, py::object DQ, py::object DDQ, py::object gravity) {
                  const Eigen::Vector3d g = toGravity(gravity);
                  return systemBatch(s, Q, DQ, DDQ, "DQ", "DDQ",
                                     [&](const auto &q, const auto &dq, const auto &ddq) { return s.computeJointTorques(q, dq, ddq, g); });
              },
              py::arg("Q"), py::arg("DQ"), py::arg("DDQ"), py::arg("gravity") = py::none(),
              "RNEA for each row of Q, DQ, DDQ (shape (n, dof) each): the torques, shape (n, dof). gravity: shape (3,), None for (0, 0, "
              "-9.81).");
            system.def(
              "computeJointAccelerationsBatch",
              [](const System &s, py::object Q, py::object DQ, py::object TAU, py::object gravity) {
                  const Eigen::Vector3d g = toGravity(gravity);
                  return systemBatch(s, Q, DQ, TAU, "DQ", "TAU",
                                     [&](const auto &q, const auto &dq, const auto &tau) { return s.computeJointAccelerations(q, dq, tau, g); });
              },
              py::arg("Q"), py::arg("DQ"), py::arg("TAU"), py::arg("gravity") = py::none(),
              "ABA for each row of Q, DQ, TAU (shape (n, dof) each): the accelerations, shape (n, dof). gravity: shape (3,), None for (0, "
              "0, -9.81).");
            system.def(
              "getMassMatrixBatch",
              [](const System &s, py::object q) {
                  const auto dof = static_cast<py::ssize_t>(s.getDoF());
                  const auto Q = toBatch(q, dof, "Q");
                  const py::ssize_t n = Q.shape(0);
                  py::array_t<double> out({ n, dof, dof });
                  double *o = out.mutable_data();
                  py::gil_scoped_release release;
                  for (py::ssize_t k = 0; k < n; ++k)
                  {
                      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                        o + k * dof * dof, dof, dof) = s.getMassMatrix(Eigen::Map<const Eigen::VectorXd>(Q.data() + k * dof, dof));
                  }
                  return out;
              },
              py::arg("Q"), "The mass matrix for each row of Q (joint positions, shape (n, dof)): shape (n, dof, dof).");
        }
    }  // namespace

    void bindSystemDynamics(py::class_<gafro::System<double>> &system)
    {
        defineDynamics(system);
        defineDynamicsDerivatives(system);
        defineDynamicsBatches(system);
    }

}  // namespace gafro_python
