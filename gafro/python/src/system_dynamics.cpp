// The dynamics of a System of any number of joints (dynamic-size vectors): inverse and forward dynamics and the mass
// matrix, one state or a batch of states (one per row, computed without the GIL).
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
        defineDynamicsBatches(system);
    }

}  // namespace gafro_python
