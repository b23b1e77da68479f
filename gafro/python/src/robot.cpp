// Systems of links and joints, inertias, robot files (YAML, and URDF where gafro::urdf is built), the dynamics of
// systems with any number of joints; the Python class Manipulator (any number of joints, decided at run time by the
// chain) and the shipped robots FrankaEmikaRobot and UR5 (fixed-size), with their batches over (n, dof) arrays.
#include "system_interface.hpp"

#include <gafro/robot/SystemWriter.hxx>
#if defined(GAFRO_PYTHON_HAS_URDF)
#include <gafro/urdf.hpp>
#endif

namespace gafro_python
{
    namespace
    {
        using System = gafro::System<double>;
        using Link = gafro::Link<double>;
        using Joint = gafro::Joint<double>;
        using Inertia = gafro::Inertia<double>;
        using Limits = gafro::JointLimits<double>;

        /// A file name: a str or an os.PathLike.
        std::string toPath(py::handle value, const char *argument)
        {
            if (py::isinstance<py::str>(value))
            {
                return value.cast<std::string>();
            }
            if (PyObject_HasAttrString(value.ptr(), "__fspath__"))
            {
                return py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
            }
            throw py::type_error(std::string(argument) + ": expected a path (str or os.PathLike), got " + describe(value));
        }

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
                    Eigen::Map<Eigen::VectorXd>(o + k * dof, dof) =
                      f(Map(Q.data() + k * dof, dof), Map(A.data() + k * dof, dof), Map(B.data() + k * dof, dof));
                }
            }
            return out;
        }
    }  // namespace

    void bindRobot(py::module_ &m)
    {
        py::enum_<gafro::JointType>(m, "JointType")
          .value("fixed", gafro::JointType::fixed)
          .value("revolute", gafro::JointType::revolute)
          .value("continuous", gafro::JointType::continuous)
          .value("prismatic", gafro::JointType::prismatic);
        m.def(
          "toString", [](gafro::JointType t) { return std::string(gafro::toString(t)); }, py::arg("type"));

        py::enum_<gafro::ReferenceFrame>(m, "ReferenceFrame", "The frame a Jacobian's twists are expressed in.")
          .value("world", gafro::ReferenceFrame::world, "The root frame (the spatial Jacobian).")
          .value("local", gafro::ReferenceFrame::local, "The end-effector frame (the body Jacobian).")
          .value("local_world_aligned", gafro::ReferenceFrame::local_world_aligned, "The end-effector origin with the root's axes.");

        // Inertia
        py::class_<Inertia> inertia(m, "Inertia", "Mass, centre of mass (body frame) and inertia tensor about the centre of mass (body axes).");
        inertia.def(py::init<>(), "Zero inertia (a massless body).");
        inertia.def(py::init([](py::handle mass, py::handle center_of_mass, py::handle tensor) {
                        return Inertia(toScalar(mass, "mass"), toEigen<3>(center_of_mass, "center_of_mass"), toEigen<3, 3>(tensor, "tensor"));
                    }),
                    py::arg("mass"), py::arg("center_of_mass"), py::arg("tensor"));
        inertia.def("mass", &Inertia::mass);
        inertia.def(
          "centerOfMass", [](const Inertia &i) { return toNumpy(i.centerOfMass()); });
        inertia.def(
          "tensorAboutCenterOfMass", [](const Inertia &i) { return toNumpy(i.tensorAboutCenterOfMass()); });
        inertia.def(
          "tensorAboutOrigin", [](const Inertia &i) { return toNumpy(i.tensorAboutOrigin()); });
        inertia.def("transformed", &Inertia::transformed, py::arg("pose"), "The same body described in the frame in which `pose` is this body frame's pose.");
        inertia.def(
          "spatialMatrix", [](const Inertia &i) { return toNumpy(i.spatialMatrix()); }, "The 6x6 spatial inertia about the frame origin, (angular, linear).");
        inertia.def("validate", &Inertia::validate, py::arg("owner"), py::arg("accept_slight") = false,
                    "ValueError naming `owner` when the inertia is not physical (with accept_slight, a slight violation passes).");
        inertia.def(
          "diagnose",
          [](const Inertia &i) {
              const gafro::InertiaDiagnosis d = i.diagnose();
              const char *severity = d.severity == gafro::InertiaDiagnosis::Severity::valid ? "valid"
                                     : d.severity == gafro::InertiaDiagnosis::Severity::slight ? "slight"
                                                                                                : "invalid";
              return py::make_tuple(severity, d.problem);
          },
          "('valid' | 'slight' | 'invalid', the problem): a slight violation of positive semi-definiteness or the triangle inequality.");
        inertia.def("balanced", &Inertia::balanced, "The principal moments replaced by their mean where they are invalid (MuJoCo's balanceinertia).");
        inertia.def(
          "__add__", [](const Inertia &a, const Inertia &b) { return a + b; }, py::is_operator());
        inertia.def("__repr__", [](const Inertia &i) {
            return "Inertia(mass " + number(i.mass()) + ", center of mass " + tuple(i.centerOfMass()) + ")";
        });

        // Joints
        py::class_<Limits> limits(m, "JointLimits");
        limits.def(py::init([](py::handle lower, py::handle upper, py::handle velocity, py::handle effort) {
                       return Limits{ toScalar(lower, "lower"), toScalar(upper, "upper"), toScalar(velocity, "velocity"), toScalar(effort, "effort") };
                   }),
                   py::arg("lower") = -std::numeric_limits<double>::infinity(), py::arg("upper") = std::numeric_limits<double>::infinity(),
                   py::arg("velocity") = std::numeric_limits<double>::infinity(), py::arg("effort") = std::numeric_limits<double>::infinity());
        limits.def_readwrite("lower", &Limits::lower);
        limits.def_readwrite("upper", &Limits::upper);
        limits.def_readwrite("velocity", &Limits::velocity);
        limits.def_readwrite("effort", &Limits::effort);
        limits.def("__repr__", [](const Limits &l) {
            return "JointLimits(lower=" + number(l.lower) + ", upper=" + number(l.upper) + ", velocity=" + number(l.velocity) +
                   ", effort=" + number(l.effort) + ")";
        });

        py::class_<Joint> joint(m, "Joint", "A joint between a parent and a child link; a value type.");
        joint.def(py::init<std::string, gafro::JointType>(), py::arg("name"), py::arg("type"));
        joint.def("getName", &Joint::getName);
        joint.def("getType", &Joint::getType);
        joint.def("isMoving", &Joint::isMoving);
        joint.def("setFrame", &Joint::setFrame, py::arg("frame"), "The pose of the joint (and of the child link at q = 0) in the parent link frame.");
        joint.def("getFrame", &Joint::getFrame);
        joint.def(
          "setAxis", [](Joint &j, py::handle axis) { j.setAxis(toEigen<3>(axis, "axis")); }, py::arg("axis"), "Stored normalised.");
        joint.def(
          "getAxis", [](const Joint &j) { return toNumpy(j.getAxis()); });
        joint.def("setLimits", &Joint::setLimits, py::arg("limits"));
        joint.def("getLimits", &Joint::getLimits);
        joint.def(
          "setMimic",
          [](Joint &j, const std::string &master, double multiplier, double offset) { j.setMimic(gafro::JointMimic<double>{ master, multiplier, offset }); },
          py::arg("joint"), py::arg("multiplier") = 1.0, py::arg("offset") = 0.0,
          "Makes this joint follow `joint`: its position is multiplier * q_joint + offset (URDF's mimic).");
        joint.def("clearMimic", &Joint::clearMimic);
        joint.def(
          "getMimic",
          [](const Joint &j) -> py::object {
              if (!j.getMimic())
              {
                  return py::none();
              }
              return py::make_tuple(j.getMimic()->joint, j.getMimic()->multiplier, j.getMimic()->offset);
          },
          "(joint, multiplier, offset) of the joint this one follows, or None.");
        joint.def("isFollower", &Joint::isFollower, "A moving joint with a mimic.");
        joint.def("setParentLink", &Joint::setParentLink, py::arg("link"));
        joint.def("setChildLink", &Joint::setChildLink, py::arg("link"));
        joint.def("getParentLink", &Joint::getParentLink);
        joint.def("getChildLink", &Joint::getChildLink);
        joint.def(
          "getMotor", [](const Joint &j, py::handle q) { return j.getMotor(toScalar(q, "q")); }, py::arg("q"),
          "The pose of the child link frame in the parent link frame at the joint position q.");
        joint.def("__repr__", [](const Joint &j) {
            return std::string("Joint('") + j.getName() + "', " + gafro::toString(j.getType()) + ", " + j.getParentLink() + " -> " + j.getChildLink() + ")";
        });
        py::class_<gafro::FixedJoint<double>, Joint>(m, "FixedJoint").def(py::init<std::string>(), py::arg("name"));
        py::class_<gafro::RevoluteJoint<double>, Joint>(m, "RevoluteJoint").def(py::init<std::string>(), py::arg("name"));
        py::class_<gafro::ContinuousJoint<double>, Joint>(m, "ContinuousJoint").def(py::init<std::string>(), py::arg("name"));
        py::class_<gafro::PrismaticJoint<double>, Joint>(m, "PrismaticJoint").def(py::init<std::string>(), py::arg("name"));

        // Links
        py::class_<gafro::LinkVisual<double>> visual(m, "LinkVisual", "Visual geometry of a link: a box, cylinder, sphere or mesh.");
        visual.def(py::init<>());
        visual.def_readwrite("type", &gafro::LinkVisual<double>::type);
        visual.def_readwrite("origin", &gafro::LinkVisual<double>::origin);
        visual.def_readwrite("parameters", &gafro::LinkVisual<double>::parameters);
        visual.def_readwrite("filename", &gafro::LinkVisual<double>::filename);

        py::class_<Link> link(m, "Link", "A rigid body of a system; a value type.");
        link.def(py::init<std::string>(), py::arg("name"));
        link.def("getName", &Link::getName);
        link.def("setInertia", &Link::setInertia, py::arg("inertia"));
        link.def("getInertia", &Link::getInertia);
        link.def("addVisual", &Link::addVisual, py::arg("visual"));
        link.def("getVisuals", &Link::getVisuals);
        link.def("__repr__", [](const Link &l) { return "Link('" + l.getName() + "')"; });

        py::class_<gafro::KinematicChain<double>> chain(m, "KinematicChain");
        chain.def("getTip", &gafro::KinematicChain<double>::getTip);
        chain.def("getJoints", &gafro::KinematicChain<double>::getJoints);
        chain.def("getMovingJoints", &gafro::KinematicChain<double>::getMovingJoints);

        // Systems
        py::class_<System> system(m, "System",
                                  "A tree of links connected by joints. finalize() validates it; joint vectors are ordered as getJointNames().");
        system.def(py::init<std::string>(), py::arg("name") = "");
        defineSystemInterface(system, [](const System &s) -> const System & { return s; });
        system.def("addLink", &System::addLink, py::arg("link"));
        system.def("addJoint", &System::addJoint, py::arg("joint"));
        system.def("setJointParent", &System::setJointParent, py::arg("joint"), py::arg("link"));
        system.def("setJointChild", &System::setJointChild, py::arg("joint"), py::arg("link"));
        system.def("addKinematicChain", &System::addKinematicChain, py::arg("name"), py::arg("tip_joint"));
        system.def("finalize", &System::finalize, "Validates the system; SystemError (a ValueError) naming the problem.");
        system.def(
          "withJointsFixed",
          [](const System &s, const std::vector<std::string> &joints, py::handle q) { return s.withJointsFixed(joints, toVectorX(q, s.getDoF(), "q")); },
          py::arg("joints"), py::arg("q"),
          "A finalized copy with the named moving joints fixed at their positions for q (followers of a fixed joint fixed with it).");
        m.def(
          "holdingJointsOffChain",
          [](py::handle s, const std::string &end_effector_joint) {
              std::vector<std::pair<std::string, double>> held;
              gafro::System<double> out = gafro::holdingJointsOffChain(toSystem(s, "system"), end_effector_joint, &held);
              return py::make_tuple(std::move(out), held);
          },
          py::arg("system"), py::arg("end_effector_joint"),
          "(system, held): the system with every moving joint off the chain to end_effector_joint fixed at 0 clamped into its limits "
          "(a follower at its coupled value), and the [(joint, position)] made fixed; a Manipulator can be made of the result.");
        system.def(
          "computeJointTorques",
          [](const System &s, py::handle q, py::handle dq, py::handle ddq, py::handle gravity, py::handle wrenches) {
              const auto n = s.getDoF();
              return toNumpy(s.computeJointTorques(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(ddq, n, "ddq"), toGravity(gravity),
                                                   toWrenches(wrenches)));
          },
          py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("gravity") = py::none(), py::arg("wrenches") = py::none(),
          "Inverse dynamics (RNEA); gravity defaults to (0, 0, -9.81); wrenches {link: Wrench} in the link frames.");
        system.def(
          "computeJointAccelerations",
          [](const System &s, py::handle q, py::handle dq, py::handle tau, py::handle gravity, py::handle wrenches) {
              const auto n = s.getDoF();
              return toNumpy(s.computeJointAccelerations(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(tau, n, "tau"),
                                                         toGravity(gravity), toWrenches(wrenches)));
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("gravity") = py::none(), py::arg("wrenches") = py::none(),
          "Forward dynamics (articulated-body algorithm).");
        system.def(
          "getMassMatrix", [](const System &s, py::handle q) { return toNumpy(s.getMassMatrix(toVectorX(q, s.getDoF(), "q"))); }, py::arg("q"),
          "The joint-space inertia matrix (CRBA).");
        system.def(
          "computeJointTorquesBatch",
          [](const System &s, py::handle Q, py::handle DQ, py::handle DDQ, py::handle gravity) {
              const Eigen::Vector3d g = toGravity(gravity);
              return systemBatch(s, Q, DQ, DDQ, "DQ", "DDQ", [&](const auto &q, const auto &dq, const auto &ddq) {
                  return s.computeJointTorques(q, dq, ddq, g);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("DDQ"), py::arg("gravity") = py::none(), "RNEA for each row of (n, dof) arrays: (n, dof).");
        system.def(
          "computeJointAccelerationsBatch",
          [](const System &s, py::handle Q, py::handle DQ, py::handle TAU, py::handle gravity) {
              const Eigen::Vector3d g = toGravity(gravity);
              return systemBatch(s, Q, DQ, TAU, "DQ", "TAU", [&](const auto &q, const auto &dq, const auto &tau) {
                  return s.computeJointAccelerations(q, dq, tau, g);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("TAU"), py::arg("gravity") = py::none(), "ABA for each row of (n, dof) arrays: (n, dof).");
        system.def(
          "getMassMatrices",
          [](const System &s, py::handle q) {
              const auto dof = static_cast<py::ssize_t>(s.getDoF());
              const auto Q = toBatch(q, dof, "Q");
              const py::ssize_t n = Q.shape(0);
              py::array_t<double> out({ n, dof, dof });
              double *o = out.mutable_data();
              py::gil_scoped_release release;
              for (py::ssize_t k = 0; k < n; ++k)
              {
                  writeRowMajor(s.getMassMatrix(Eigen::Map<const Eigen::VectorXd>(Q.data() + k * dof, dof)), o + k * dof * dof);
              }
              return out;
          },
          py::arg("Q"), "The mass matrix for each row of an (n, dof) array: (n, dof, dof).");
        system.def("__repr__", [](const System &s) {
            return "System('" + s.getName() + "', " + std::to_string(s.getLinks().size()) + " links, " + std::to_string(s.getJoints().size()) +
                   " joints" + (s.isFinalized() ? ", " + std::to_string(s.getDoF()) + " moving" : std::string(", not finalized")) + ")";
        });

        // Robot files
        py::enum_<gafro::InertiaPolicy>(m, "InertiaPolicy", "What the loaders do with a slightly invalid inertia tensor.")
          .value("warn", gafro::InertiaPolicy::warn)
          .value("strict", gafro::InertiaPolicy::strict)
          .value("balance", gafro::InertiaPolicy::balance)
          .value("ignore", gafro::InertiaPolicy::ignore);
        const auto options = [](gafro::InertiaPolicy inertia) {
            gafro::RobotFileOptions o;
            o.inertia = inertia;
            return o;
        };
        m.def(
          "loadSystem",
          [options](py::handle path, gafro::InertiaPolicy inertia) { return gafro::loadSystem<double>(toPath(path, "path"), options(inertia)); },
          py::arg("path"), py::arg("inertia") = gafro::InertiaPolicy::warn,
          "Reads and finalizes a YAML robot file; RobotFileError (a RuntimeError) with file and line for every problem.");
        m.def(
          "loadSystemFromString",
          [options](const std::string &yaml, const std::string &source, gafro::InertiaPolicy inertia) {
              return gafro::loadSystemFromString<double>(yaml, source, options(inertia));
          },
          py::arg("yaml"), py::arg("source") = "<string>", py::arg("inertia") = gafro::InertiaPolicy::warn);
        m.def("robotDirectory", &gafro::robotDirectory, "The directory of the shipped robot files (panda.yaml, ur5.yaml).");
        m.def(
          "toRobotFile", [](py::handle s, const std::string &comment) { return gafro::toRobotFile(toSystem(s, "system"), comment); }, py::arg("system"),
          py::arg("comment") = "", "The YAML robot file of a system.");
        m.def(
          "saveSystem",
          [](py::handle s, py::handle path, const std::string &comment) { gafro::saveSystem(toSystem(s, "system"), toPath(path, "path"), comment); },
          py::arg("system"), py::arg("path"), py::arg("comment") = "");
#if defined(GAFRO_PYTHON_HAS_URDF)
        m.def(
          "loadSystemFromUrdf",
          [options](py::handle path, gafro::InertiaPolicy inertia) { return gafro::loadSystemFromUrdf<double>(toPath(path, "path"), options(inertia)); },
          py::arg("path"), py::arg("inertia") = gafro::InertiaPolicy::warn,
          "A finalized System from a URDF file (mimic joints as followers); RobotFileError with file and line for every problem.");
        m.def(
          "loadSystemFromUrdfString",
          [options](const std::string &xml, const std::string &source, gafro::InertiaPolicy inertia) {
              return gafro::loadSystemFromUrdfString<double>(xml, source, options(inertia));
          },
          py::arg("xml"), py::arg("source") = "<string>", py::arg("inertia") = gafro::InertiaPolicy::warn);
        m.attr("has_urdf") = true;
#else
        m.attr("has_urdf") = false;
#endif
    }

}  // namespace gafro_python

namespace gafro_python
{
    std::unique_ptr<AnyManipulator> makeManipulator(gafro::System<double> system, const std::string &end_effector_joint)
    {
        // Any number of joints, decided by the chain (gafro::Manipulator<double, Eigen::Dynamic>).
        return makeManipulatorOf<Eigen::Dynamic>(std::move(system), end_effector_joint);
    }

    namespace
    {
        struct PyFrankaEmikaRobot : PyManipulator
        {};
        struct PyUR5 : PyManipulator
        {};

        /// A joint vector of the manipulator's size, as an array that stays alive while its data is used.
        py::array_t<double, py::array::c_style> joints(const AnyManipulator &m, py::handle value, const char *argument)
        {
            auto array = toArray(value, argument);
            requireShape(array, { m.dof() }, argument);
            return array;
        }

        py::array_t<double> matrixResult(py::ssize_t rows, py::ssize_t cols)
        {
            return py::array_t<double>({ rows, cols });
        }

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

        /// A batch function over rows of Q: `shape` is the shape of one result, `f(q, n, out)` fills them.
        template <class F>
        py::array_t<double> batch(const AnyManipulator &m, py::handle q, std::vector<py::ssize_t> shape, F f)
        {
            const auto Q = toBatch(q, m.dof(), "Q");
            shape.insert(shape.begin(), Q.shape(0));
            py::array_t<double> out(shape);
            double *o = out.mutable_data();
            {
                py::gil_scoped_release release;
                f(Q.data(), static_cast<Eigen::Index>(Q.shape(0)), o);
            }
            return out;
        }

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

        py::array_t<double> jacobianOf(const AnyManipulator &m, py::handle q, gafro::ReferenceFrame frame)
        {
            const auto a = joints(m, q, "q");
            auto out = matrixResult(6, m.dof());
            m.jacobian(a.data(), frame, out.mutable_data());
            return out;
        }

        py::array_t<double> jacobiansOf(const AnyManipulator &m, py::handle q, gafro::ReferenceFrame frame)
        {
            return batch(m, q, { 6, m.dof() }, [&m, frame](const double *Q, Eigen::Index n, double *o) { m.jacobians(Q, n, frame, o); });
        }

        std::string representation(const PyManipulator &m, const char *name)
        {
            return std::string(name) + "(" + std::to_string(m.impl->dof()) + " joints, end effector '" + m.impl->endEffectorJoint() + "')";
        }
    }  // namespace

    void bindManipulator(py::module_ &m)
    {
        using Self = PyManipulator;
        py::class_<Self> cls(m, "Manipulator",
                             "A System whose moving joints form one chain from the root to an end-effector joint (any number of joints). Joint "
                             "vectors are numpy arrays of shape (dof,); the batch functions take (n, dof) arrays.");
        cls.def(py::init([](py::handle system, const std::string &end_effector_joint) {
                    return Self{ makeManipulator(toSystem(system, "system"), end_effector_joint) };
                }),
                py::arg("system"), py::arg("end_effector_joint"),
                "The chain of `system` (finalized if it is not) to `end_effector_joint`; SystemError for an unknown joint, ValueError when "
                "the chain has no moving joint, or moving joints are off it (gafro.holdingJointsOffChain fixes them).");
        defineSystemInterface(cls, [](const Self &s) -> const gafro::System<double> & { return s.impl->system(); });
        cls.def(
          "getSystem", [](const Self &s) { return s.impl->system(); }, "A copy of the System.");
        cls.def(
          "getEEJoint", [](const Self &s) { return s.impl->endEffectorJoint(); });
        cls.def(
          "getJointLimitsMin",
          [](const Self &s) { return toNumpy(Eigen::Map<const Eigen::VectorXd>(s.impl->limitsMin(), s.impl->dof())); });
        cls.def(
          "getJointLimitsMax",
          [](const Self &s) { return toNumpy(Eigen::Map<const Eigen::VectorXd>(s.impl->limitsMax(), s.impl->dof())); });
        cls.def(
          "getRandomConfiguration",
          [](const Self &s, std::uint64_t seed) {
              py::array_t<double> out(s.impl->dof());
              s.impl->randomConfiguration(seed, out.mutable_data());
              return out;
          },
          py::arg("seed"), "A configuration drawn uniformly within the limits (joints without finite limits in [-pi, pi]).");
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
          py::arg("n"), py::arg("seed"), "n configurations from one generator: an (n, dof) array.");

        // Kinematics
        cls.def(
          "getEEMotor",
          [](const Self &s, py::handle q) {
              const auto a = joints(*s.impl, q, "q");
              return s.impl->eeMotor(a.data());
          },
          py::arg("q"), "The pose of the end-effector frame in the root frame.");
        cls.def(
          "getJointMotor",
          [](const Self &s, int i, py::handle q) {
              const auto a = joints(*s.impl, q, "q");
              return s.impl->jointMotor(i, a.data());
          },
          py::arg("i"), py::arg("q"), "The pose of the frame of moving joint i; ValueError for i outside [0, dof).");
        cls.def(
          "getJacobian", [](const Self &s, py::handle q, gafro::ReferenceFrame frame) { return jacobianOf(*s.impl, q, frame); }, py::arg("q"),
          py::arg("frame"), "The geometric Jacobian (6, dof), rows e12, e13, e23, e1i, e2i, e3i (ScrewLayout), in `frame`.");
        cls.def(
          "getEEGeometricJacobian", [](const Self &s, py::handle q) { return jacobianOf(*s.impl, q, gafro::ReferenceFrame::world); }, py::arg("q"),
          "getJacobian(q, ReferenceFrame.world).");
        cls.def(
          "getEEFrameJacobian", [](const Self &s, py::handle q) { return jacobianOf(*s.impl, q, gafro::ReferenceFrame::local); }, py::arg("q"),
          "getJacobian(q, ReferenceFrame.local).");
        cls.def(
          "getEEAnalyticJacobian",
          [](const Self &s, py::handle q) {
              const auto a = joints(*s.impl, q, "q");
              auto out = matrixResult(8, s.impl->dof());
              s.impl->analyticJacobian(a.data(), out.mutable_data());
              return out;
          },
          py::arg("q"), "d(motor coefficients)/dq: (8, dof).");

        // Dynamics
        cls.def(
          "computeJointTorques",
          [](const Self &s, py::handle q, py::handle dq, py::handle ddq, py::handle gravity, py::handle end_effector_wrench,
             py::handle wrenches) -> py::array_t<double> {
              const AnyManipulator &m = *s.impl;
              if (!wrenches.is_none())
              {
                  if (!end_effector_wrench.is_none())
                  {
                      throw py::value_error("computeJointTorques: give end_effector_wrench or wrenches, not both");
                  }
                  const auto n = m.dof();
                  return toNumpy(m.system().computeJointTorques(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(ddq, n, "ddq"),
                                                                toGravity(gravity), toWrenches(wrenches)));
              }
              const auto a = joints(m, q, "q"), b = joints(m, dq, "dq"), c = joints(m, ddq, "ddq");
              gafro::Wrench<double> storage;
              const auto *w = toWrench(end_effector_wrench, storage);
              py::array_t<double> out(m.dof());
              m.torques(a.data(), b.data(), c.data(), toGravity(gravity), w, out.mutable_data());
              return out;
          },
          py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("gravity") = py::none(), py::arg("end_effector_wrench") = py::none(),
          py::arg("wrenches") = py::none(),
          "Inverse dynamics (RNEA); gravity defaults to (0, 0, -9.81); a Wrench on the end effector (in its frame, about its origin), or "
          "wrenches {link: Wrench} on named links (each in its link frame).");
        cls.def(
          "computeJointAccelerations",
          [](const Self &s, py::handle q, py::handle dq, py::handle tau, py::handle gravity, py::handle end_effector_wrench,
             py::handle wrenches) -> py::array_t<double> {
              const AnyManipulator &m = *s.impl;
              if (!wrenches.is_none())
              {
                  if (!end_effector_wrench.is_none())
                  {
                      throw py::value_error("computeJointAccelerations: give end_effector_wrench or wrenches, not both");
                  }
                  const auto n = m.dof();
                  return toNumpy(m.system().computeJointAccelerations(toVectorX(q, n, "q"), toVectorX(dq, n, "dq"), toVectorX(tau, n, "tau"),
                                                                      toGravity(gravity), toWrenches(wrenches)));
              }
              const auto a = joints(m, q, "q"), b = joints(m, dq, "dq"), c = joints(m, tau, "tau");
              gafro::Wrench<double> storage;
              const auto *w = toWrench(end_effector_wrench, storage);
              py::array_t<double> out(m.dof());
              m.accelerations(a.data(), b.data(), c.data(), toGravity(gravity), w, out.mutable_data());
              return out;
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("gravity") = py::none(), py::arg("end_effector_wrench") = py::none(),
          py::arg("wrenches") = py::none(), "Forward dynamics (articulated-body algorithm), the same options.");
        cls.def(
          "getMassMatrix",
          [](const Self &s, py::handle q) {
              const auto a = joints(*s.impl, q, "q");
              auto out = matrixResult(s.impl->dof(), s.impl->dof());
              s.impl->massMatrix(a.data(), out.mutable_data());
              return out;
          },
          py::arg("q"), "The joint-space inertia matrix (CRBA), (dof, dof).");

        // Batches: one row of Q per sample, computed in C++ without the GIL.
        cls.def(
          "getEEMotors",
          [](const Self &s, py::handle q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { 4, 4 }, [&m](const double *Q, Eigen::Index n, double *o) { m.eeMotors(Q, n, o); });
          },
          py::arg("Q"), "The end-effector poses of the rows of an (n, dof) array as homogeneous matrices: (n, 4, 4).");
        cls.def(
          "getEEMotorCoefficients",
          [](const Self &s, py::handle q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { 8 }, [&m](const double *Q, Eigen::Index n, double *o) { m.eeMotorCoefficients(Q, n, o); });
          },
          py::arg("Q"), "The end-effector motors of the rows of an (n, dof) array as coefficients (Motor.bladeList() order): (n, 8).");
        cls.def(
          "getJacobians", [](const Self &s, py::handle q, gafro::ReferenceFrame frame) { return jacobiansOf(*s.impl, q, frame); }, py::arg("Q"),
          py::arg("frame"), "getJacobian for each row of an (n, dof) array: (n, 6, dof).");
        cls.def(
          "getEEGeometricJacobians", [](const Self &s, py::handle q) { return jacobiansOf(*s.impl, q, gafro::ReferenceFrame::world); },
          py::arg("Q"), "(n, 6, dof).");
        cls.def(
          "getEEFrameJacobians", [](const Self &s, py::handle q) { return jacobiansOf(*s.impl, q, gafro::ReferenceFrame::local); }, py::arg("Q"),
          "(n, 6, dof).");
        cls.def(
          "getEEAnalyticJacobians",
          [](const Self &s, py::handle q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { 8, m.dof() }, [&m](const double *Q, Eigen::Index n, double *o) { m.analyticJacobians(Q, n, o); });
          },
          py::arg("Q"), "(n, 8, dof).");
        cls.def(
          "computeJointTorquesBatch",
          [](const Self &s, py::handle q, py::handle dq, py::handle ddq, py::handle gravity) {
              const AnyManipulator &m = *s.impl;
              const Eigen::Vector3d g = toGravity(gravity);
              return dynamicsBatch(m, q, dq, ddq, "DQ", "DDQ", [&m, &g](const double *Q, const double *A, const double *B, Eigen::Index n, double *o) {
                  m.torquesBatch(Q, A, B, n, g, o);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("DDQ"), py::arg("gravity") = py::none(), "RNEA for each row of (n, dof) arrays: (n, dof).");
        cls.def(
          "computeJointAccelerationsBatch",
          [](const Self &s, py::handle q, py::handle dq, py::handle tau, py::handle gravity) {
              const AnyManipulator &m = *s.impl;
              const Eigen::Vector3d g = toGravity(gravity);
              return dynamicsBatch(m, q, dq, tau, "DQ", "TAU", [&m, &g](const double *Q, const double *A, const double *B, Eigen::Index n, double *o) {
                  m.accelerationsBatch(Q, A, B, n, g, o);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("TAU"), py::arg("gravity") = py::none(), "ABA for each row of (n, dof) arrays: (n, dof).");
        cls.def(
          "getMassMatrices",
          [](const Self &s, py::handle q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { m.dof(), m.dof() }, [&m](const double *Q, Eigen::Index n, double *o) { m.massMatrices(Q, n, o); });
          },
          py::arg("Q"), "(n, dof, dof).");
        cls.def("__repr__", [](const Self &s) { return representation(s, "Manipulator"); });

        py::class_<PyFrankaEmikaRobot, Self>(m, "FrankaEmikaRobot", "The Franka Emika Panda (7 joints), loaded from the shipped panda.yaml.")
          .def(py::init([](const std::string &end_effector_joint) {
                   PyFrankaEmikaRobot robot;
                   robot.impl = makeFrankaEmikaRobot(end_effector_joint);
                   return robot;
               }),
               py::arg("end_effector_joint") = "panda_hand_tcp_joint")
          .def("__repr__", [](const Self &s) { return representation(s, "FrankaEmikaRobot"); });
        py::class_<PyUR5, Self>(m, "UR5", "The Universal Robots UR5 (6 joints), loaded from the shipped ur5.yaml.")
          .def(py::init([](const std::string &end_effector_joint) {
                   PyUR5 robot;
                   robot.impl = makeUR5(end_effector_joint);
                   return robot;
               }),
               py::arg("end_effector_joint") = "wrist_3_joint")
          .def("__repr__", [](const Self &s) { return representation(s, "UR5"); });
    }

}  // namespace gafro_python
