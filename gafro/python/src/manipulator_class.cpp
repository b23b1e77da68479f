// The class Manipulator (a chain of any number of joints, decided at run time) with its system, limits and random
// configurations, and the shipped robots FrankaEmikaRobot and UR5 (fixed-size) as its subclasses. The kinematics and
// dynamics are in manipulator_kinematics.cpp and manipulator_dynamics.cpp.
#include "bindings.hpp"
#include "system_interface.hpp"

namespace gafro_python
{
    std::unique_ptr<AnyManipulator> makeManipulator(gafro::System<double> system, const std::string &end_effector_joint)
    {
        // Any number of joints, decided by the chain (gafro::Manipulator<double, Eigen::Dynamic>).
        return makeManipulatorOf<Eigen::Dynamic>(std::move(system), end_effector_joint);
    }

    namespace
    {
        using Self = PyManipulator;

        /// The Python classes of the shipped robots: a Manipulator made by the robot's C++ class.
        struct PyFrankaEmikaRobot : PyManipulator
        {};
        struct PyUR5 : PyManipulator
        {};

        /// "Name(n joints, end effector 'joint')".
        std::string representation(const PyManipulator &m, const char *name)
        {
            return std::string(name) + "(" + std::to_string(m.impl->dof()) + " joints, end effector '" + m.impl->endEffectorJoint() + "')";
        }
    }  // namespace

    py::class_<PyManipulator> bindManipulatorClass(py::module_ &m)
    {
        py::class_<Self> cls(m, "Manipulator",
                             "A System whose moving joints form one chain from the root to an end-effector joint (any number of joints). Joint "
                             "vectors are numpy arrays of shape (dof,); the batch functions (<single-sample name>Batch) take (n, dof) "
                             "arrays.");
        cls.def(py::init([](py::object system, const std::string &end_effector_joint) {
                    return Self{ makeManipulator(toSystem(system, "system"), end_effector_joint) };
                }),
                py::arg("system"), py::arg("end_effector_joint"),
                "The chain of `system` (a System or a Manipulator; finalized if it is not) to the joint named `end_effector_joint`; "
                "RobotSystemError for an unknown joint, ValueError when the chain has no moving joint, or moving joints are off it "
                "(gafro.holdingJointsOffChain fixes them).");
        defineSystemInterface(cls, [](const Self &s) -> const gafro::System<double> & { return s.impl->system(); });
        cls.def(
          "getSystem", [](const Self &s) { return s.impl->system(); }, "A copy of the System.");
        cls.def(
          "getEEJoint", [](const Self &s) { return s.impl->endEffectorJoint(); }, "The name of the end-effector joint.");
        cls.def(
          "getJointLimitsMin", [](const Self &s) { return numpyOrder(Eigen::Map<const Eigen::VectorXd>(s.impl->limitsMin(), s.impl->dof())); },
          "The lower position limits of the joints, shape (dof,) (radians or metres; -inf where there is none).");
        cls.def(
          "getJointLimitsMax", [](const Self &s) { return numpyOrder(Eigen::Map<const Eigen::VectorXd>(s.impl->limitsMax(), s.impl->dof())); },
          "The upper position limits of the joints, shape (dof,) (radians or metres; inf where there is none).");
        cls.def(
          "getRandomConfiguration",
          [](const Self &s, std::uint64_t seed) {
              py::array_t<double> out(s.impl->dof());
              s.impl->randomConfiguration(seed, out.mutable_data());
              return out;
          },
          py::arg("seed"),
          "A configuration drawn uniformly within the limits (joints without finite limits in [-pi, pi]), shape (dof,); seed: an "
          "integer >= 0 for the generator.");
        cls.def(
          "getRandomConfigurations",
          [](const Self &s, py::ssize_t n, std::uint64_t seed) {
              if (n < 0)
              {
                  throw py::value_error("n: expected a count >= 0, got " + std::to_string(n));
              }
              auto out = matrixResult(n, s.impl->dof());
              s.impl->randomConfigurations(seed, n, out.mutable_data());
              return out;
          },
          py::arg("n"), py::arg("seed"), "n configurations from one generator seeded with `seed`: shape (n, dof).");
        cls.def(
          "__repr__", [](const Self &s) { return representation(s, "Manipulator"); }, "Manipulator(n joints, end effector 'joint').");
        return cls;
    }

    void bindShippedRobots(py::module_ &m)
    {
        py::class_<PyFrankaEmikaRobot, Self>(m, "FrankaEmikaRobot", "The Franka Emika Panda (7 joints), loaded from the shipped panda.yaml.")
          .def(py::init([](const std::string &end_effector_joint) {
                   PyFrankaEmikaRobot robot;
                   robot.impl = makeFrankaEmikaRobot(end_effector_joint);
                   return robot;
               }),
               py::arg("end_effector_joint") = "panda_hand_tcp_joint",
               "The Panda's 7-joint arm to the joint named `end_effector_joint` (default: the tool centre point, 0.1034 m beyond the "
               "hand), the fingers held closed (at 0); joint vectors have shape (7,).")
          .def(
            "__repr__", [](const Self &s) { return representation(s, "FrankaEmikaRobot"); }, "FrankaEmikaRobot(7 joints, end effector 'joint').");
        py::class_<PyUR5, Self>(m, "UR5", "The Universal Robots UR5 (6 joints), loaded from the shipped ur5.yaml.")
          .def(py::init([](const std::string &end_effector_joint) {
                   PyUR5 robot;
                   robot.impl = makeUR5(end_effector_joint);
                   return robot;
               }),
               py::arg("end_effector_joint") = "wrist_3_joint",
               "The UR5's chain to the joint named `end_effector_joint`; joint vectors have shape (6,).")
          .def(
            "__repr__", [](const Self &s) { return representation(s, "UR5"); }, "UR5(6 joints, end effector 'joint').");
    }

}  // namespace gafro_python
