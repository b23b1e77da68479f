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
        py::enum_<gafro::JointType>(m, "JointType", "How a joint moves its child link, like a URDF joint's type.")
          .value("fixed", gafro::JointType::fixed, "No motion: the child link is rigidly attached.")
          .value("revolute", gafro::JointType::revolute, "A rotation about the joint axis within the limits (radians).")
          .value("continuous", gafro::JointType::continuous, "A rotation about the joint axis without position limits (radians).")
          .value("prismatic", gafro::JointType::prismatic, "A translation along the joint axis (metres).");
        m.def(
          "toString", [](gafro::JointType t) { return std::string(gafro::toString(t)); }, py::arg("type"),
          "The name of a joint type: 'fixed', 'revolute', 'continuous' or 'prismatic'.");

        py::enum_<gafro::ReferenceFrame>(m, "ReferenceFrame", "The frame a Jacobian's twists are expressed in.")
          .value("world", gafro::ReferenceFrame::world, "The root frame (the spatial Jacobian).")
          .value("local", gafro::ReferenceFrame::local, "The end-effector frame (the body Jacobian).")
          .value("local_world_aligned", gafro::ReferenceFrame::local_world_aligned, "The end-effector origin with the root's axes.");

        // Inertia
        py::class_<Inertia> inertia(m, "Inertia", "Mass, centre of mass (body frame) and inertia tensor about the centre of mass (body axes).");
        inertia.def(py::init<>(), "Zero inertia (a massless body).");
        inertia.def(py::init([](py::object mass, py::object center_of_mass, py::object tensor) {
                        return Inertia(toScalar(mass, "mass"), toEigen<3>(center_of_mass, "center_of_mass"), toEigen<3, 3>(tensor, "tensor"));
                    }),
                    py::arg("mass"), py::arg("center_of_mass"), py::arg("tensor"),
                    "mass: a number (kg); center_of_mass: shape (3,), in the body frame (metres); tensor: the inertia tensor about the "
                    "centre of mass in body axes, shape (3, 3) (kg m^2).");
        inertia.def("mass", &Inertia::mass, "The mass (kg).");
        inertia.def(
          "centerOfMass", [](const Inertia &i) { return numpyOrder(i.centerOfMass()); }, "The centre of mass c in the body frame, shape (3,) (metres).");
        inertia.def(
          "tensorAboutCenterOfMass", [](const Inertia &i) { return numpyOrder(i.tensorAboutCenterOfMass()); },
          "The inertia tensor I_c about the centre of mass, in body axes, shape (3, 3) (kg m^2).");
        inertia.def(
          "tensorAboutOrigin", [](const Inertia &i) { return numpyOrder(i.tensorAboutOrigin()); },
          "The tensor about the frame origin, I_c + m (|c|^2 1 - c c^T), shape (3, 3).");
        inertia.def("transformed", &Inertia::transformed, py::arg("pose"),
                    "The same body described in the frame in which `pose` (a Motor) is this body frame's pose.");
        inertia.def(
          "spatialMatrix", [](const Inertia &i) { return numpyOrder(i.spatialMatrix()); },
          "The spatial inertia about the frame origin, acting on (angular, linear) velocities, shape (6, 6).");
        inertia.def("validate", &Inertia::validate, py::arg("owner"), py::arg("accept_slight") = false,
                    "ValueError naming `owner` (a str) when the mass is negative or not finite, the tensor not symmetric, not positive "
                    "semi-definite, or its principal moments break the triangle inequality; with accept_slight, a slight violation passes.");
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
          "__add__", [](const Inertia &a, const Inertia &b) { return a + b; }, py::arg("other"), py::is_operator(),
          "Two rigidly joined bodies described in one frame: other is an Inertia in the same frame.");
        inertia.def(
          "__repr__", [](const Inertia &i) { return "Inertia(mass " + number(i.mass()) + ", center of mass " + tuple(i.centerOfMass()) + ")"; },
          "Inertia(mass m, center of mass (x, y, z)).");

        // Joints
        py::class_<Limits> limits(m, "JointLimits",
                                  "The limits of a joint: position (radians, or metres for a prismatic joint), velocity and effort; "
                                  "infinite when absent.");
        limits.def(py::init([](py::object lower, py::object upper, py::object velocity, py::object effort) {
                       return Limits{ toScalar(lower, "lower"), toScalar(upper, "upper"), toScalar(velocity, "velocity"), toScalar(effort, "effort") };
                   }),
                   py::arg("lower") = -std::numeric_limits<double>::infinity(), py::arg("upper") = std::numeric_limits<double>::infinity(),
                   py::arg("velocity") = std::numeric_limits<double>::infinity(), py::arg("effort") = std::numeric_limits<double>::infinity(),
                   "Each limit a number; the ones not given are infinite (no limit).");
        limits.def_readwrite("lower", &Limits::lower, "The lower position limit (radians, or metres for a prismatic joint).");
        limits.def_readwrite("upper", &Limits::upper, "The upper position limit (radians, or metres for a prismatic joint).");
        limits.def_readwrite("velocity", &Limits::velocity, "The velocity limit (rad/s or m/s), >= 0.");
        limits.def_readwrite("effort", &Limits::effort, "The effort limit (N m or N), >= 0.");
        limits.def(
          "__repr__",
          [](const Limits &l) {
              return "JointLimits(lower=" + number(l.lower) + ", upper=" + number(l.upper) + ", velocity=" + number(l.velocity) +
                     ", effort=" + number(l.effort) + ")";
          },
          "JointLimits(lower=..., upper=..., velocity=..., effort=...).");

        py::class_<Joint> joint(m, "Joint",
                                "A joint between a parent and a child link; a value type. Its frame is the pose of the joint (and of the "
                                "child link at q = 0) in the parent link's frame; a moving joint turns about (revolute, continuous) or "
                                "slides along (prismatic) its unit axis, given in the joint frame, like a URDF joint.");
        joint.def(py::init<std::string, gafro::JointType>(), py::arg("name"), py::arg("type"),
                  "A joint of a name and a JointType, at the identity frame with the axis (1, 0, 0) and no limits.");
        joint.def("getName", &Joint::getName, "The joint's name.");
        joint.def("getType", &Joint::getType, "The JointType.");
        joint.def("isMoving", &Joint::isMoving, "Whether the joint moves (any type but fixed).");
        joint.def("setFrame", &Joint::setFrame, py::arg("frame"),
                  "Sets the pose of the joint (and of the child link at q = 0) in the parent link frame: a Motor.");
        joint.def("getFrame", &Joint::getFrame, "The pose of the joint in the parent link frame, a Motor.");
        joint.def(
          "setAxis", [](Joint &j, py::object axis) { j.setAxis(toEigen<3>(axis, "axis")); }, py::arg("axis"),
          "Sets the axis in the joint frame, shape (3,), stored normalised (a zero or non-finite axis is stored as given, and "
          "System.finalize rejects it).");
        joint.def(
          "getAxis", [](const Joint &j) { return numpyOrder(j.getAxis()); }, "The unit axis in the joint frame, shape (3,).");
        joint.def("setLimits", &Joint::setLimits, py::arg("limits"), "Sets the JointLimits.");
        joint.def("getLimits", &Joint::getLimits, "The JointLimits.");
        joint.def(
          "setMimic",
          [](Joint &j, const std::string &master, double multiplier, double offset) { j.setMimic(gafro::JointMimic<double>{ master, multiplier, offset }); },
          py::arg("joint"), py::arg("multiplier") = 1.0, py::arg("offset") = 0.0,
          "Makes this joint follow the joint named `joint`: its position is multiplier * q_joint + offset (URDF's mimic; checked by "
          "System.finalize, ignored on a fixed joint).");
        joint.def("clearMimic", &Joint::clearMimic, "Removes the mimic: the joint moves on its own again.");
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
        joint.def("setParentLink", &Joint::setParentLink, py::arg("link"), "Sets the name of the parent link.");
        joint.def("setChildLink", &Joint::setChildLink, py::arg("link"), "Sets the name of the child link.");
        joint.def("getParentLink", &Joint::getParentLink, "The name of the parent link.");
        joint.def("getChildLink", &Joint::getChildLink, "The name of the child link.");
        joint.def(
          "getMotor", [](const Joint &j, py::object q) { return j.getMotor(toScalar(q, "q")); }, py::arg("q"),
          "The pose of the child link frame in the parent link frame at the joint position q (a number: radians, or metres for a "
          "prismatic joint).");
        joint.def(
          "__repr__",
          [](const Joint &j) {
              return std::string("Joint('") + j.getName() + "', " + gafro::toString(j.getType()) + ", " + j.getParentLink() + " -> " +
                     j.getChildLink() + ")";
          },
          "Joint('name', type, parent -> child).");
        py::class_<gafro::FixedJoint<double>, Joint>(m, "FixedJoint", "A Joint of type fixed.")
          .def(py::init<std::string>(), py::arg("name"), "A fixed joint of a name.");
        py::class_<gafro::RevoluteJoint<double>, Joint>(m, "RevoluteJoint", "A Joint of type revolute.")
          .def(py::init<std::string>(), py::arg("name"), "A revolute joint of a name.");
        py::class_<gafro::ContinuousJoint<double>, Joint>(m, "ContinuousJoint", "A Joint of type continuous.")
          .def(py::init<std::string>(), py::arg("name"), "A continuous joint of a name.");
        py::class_<gafro::PrismaticJoint<double>, Joint>(m, "PrismaticJoint", "A Joint of type prismatic.")
          .def(py::init<std::string>(), py::arg("name"), "A prismatic joint of a name.");

        // Links
        py::class_<gafro::LinkVisual<double>> visual(m, "LinkVisual",
                                                     "Visual geometry of a link, for display: a primitive (box, cylinder, sphere) or a mesh, "
                                                     "placed by `origin` in the link frame. Lengths are metres.");
        visual.def(py::init<>(), "An empty visual: no type, the identity origin, no parameters.");
        visual.def_readwrite("type", &gafro::LinkVisual<double>::type, "'box', 'cylinder', 'sphere' or 'mesh'.");
        visual.def_readwrite("origin", &gafro::LinkVisual<double>::origin, "The pose of the geometry in the link frame, a Motor.");
        visual.def_readwrite("parameters", &gafro::LinkVisual<double>::parameters,
                             "{name: [numbers]}: box: size [x, y, z]; cylinder: radius [r], length [l]; sphere: radius [r]; mesh: scale "
                             "[sx, sy, sz] when given (metres).");
        visual.def_readwrite("filename", &gafro::LinkVisual<double>::filename, "The mesh file of a mesh; empty otherwise.");

        py::class_<Link> link(m, "Link", "A rigid body of a system; a value type.");
        link.def(py::init<std::string>(), py::arg("name"), "A link of a name, without inertia or visuals.");
        link.def("getName", &Link::getName, "The link's name.");
        link.def("setInertia", &Link::setInertia, py::arg("inertia"), "Sets the link's Inertia (in the link frame).");
        link.def("getInertia", &Link::getInertia, "The link's Inertia (in the link frame).");
        link.def("addVisual", &Link::addVisual, py::arg("visual"), "Adds a LinkVisual; a link may have several, kept in order.");
        link.def("getVisuals", &Link::getVisuals, "The LinkVisuals, in the order they were added.");
        link.def(
          "__repr__", [](const Link &l) { return "Link('" + l.getName() + "')"; }, "Link('name').");

        py::class_<gafro::KinematicChain<double>> chain(m, "KinematicChain", "The path of joints from the root link to a tip joint.");
        chain.def("getTip", &gafro::KinematicChain<double>::getTip, "The name of the tip joint.");
        chain.def("getJoints", &gafro::KinematicChain<double>::getJoints, "The names of all joints from the root to the tip, fixed ones included.");
        chain.def("getMovingJoints", &gafro::KinematicChain<double>::getMovingJoints, "The names of the moving joints of the chain, root first.");

        // Systems
        py::class_<System> system(m, "System",
                                  "A tree of links connected by joints. finalize() validates it; joint vectors are ordered as getJointNames().");
        system.def(py::init<std::string>(), py::arg("name") = "", "An empty system of a name; add links and joints, then finalize().");
        defineSystemInterface(system, [](const System &s) -> const System & { return s; });
        system.def("addLink", &System::addLink, py::arg("link"), "Adds a copy of a Link.");
        system.def("addJoint", &System::addJoint, py::arg("joint"), "Adds a copy of a Joint; it names its parent and child link.");
        system.def("setJointParent", &System::setJointParent, py::arg("joint"), py::arg("link"),
                   "Connects the joint named `joint` to its parent link named `link`.");
        system.def("setJointChild", &System::setJointChild, py::arg("joint"), py::arg("link"),
                   "Connects the joint named `joint` to its child link named `link`.");
        system.def("addKinematicChain", &System::addKinematicChain, py::arg("name"), py::arg("tip_joint"),
                   "Registers the chain from the root to the joint named `tip_joint` under `name` (after finalize()).");
        system.def("finalize", &System::finalize,
                   "Validates the system (unique names, existing links, one root, no cycle, physical inertias, non-zero axes, lower <= upper "
                   "limits) and prepares the algorithms; RobotSystemError (a ValueError) naming the element and the problem.");
        system.def(
          "withJointsFixed",
          [](const System &s, const std::vector<std::string> &joints, py::object q) { return s.withJointsFixed(joints, toVectorX(q, s.getDoF(), "q")); },
          py::arg("joints"), py::arg("q"),
          "A finalized copy with the named moving joints fixed at their positions for q (followers of a fixed joint fixed with it). "
          "joints: a list of names; q: joint positions, shape (dof,); RobotSystemError for a joint that does not exist or does not move.");
        m.def(
          "holdingJointsOffChain",
          [](py::object s, const std::string &end_effector_joint) {
              std::vector<std::pair<std::string, double>> held;
              gafro::System<double> out = gafro::holdingJointsOffChain(toSystem(s, "system"), end_effector_joint, &held);
              return py::make_tuple(std::move(out), held);
          },
          py::arg("system"), py::arg("end_effector_joint"),
          "(system, held): the system (a System or a Manipulator's) with every moving joint off the chain to end_effector_joint fixed "
          "at 0 clamped into its limits (a follower at its coupled value), and the [(joint, position)] made fixed; a Manipulator can "
          "be made of the result. ValueError for a joint off the chain that follows a joint on it.");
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
        system.def(
          "computeJointTorquesBatch",
          [](const System &s, py::object Q, py::object DQ, py::object DDQ, py::object gravity) {
              const Eigen::Vector3d g = toGravity(gravity);
              return systemBatch(s, Q, DQ, DDQ, "DQ", "DDQ", [&](const auto &q, const auto &dq, const auto &ddq) {
                  return s.computeJointTorques(q, dq, ddq, g);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("DDQ"), py::arg("gravity") = py::none(),
          "RNEA for each row of Q, DQ, DDQ (shape (n, dof) each): the torques, shape (n, dof). gravity: shape (3,), None for (0, 0, "
          "-9.81).");
        system.def(
          "computeJointAccelerationsBatch",
          [](const System &s, py::object Q, py::object DQ, py::object TAU, py::object gravity) {
              const Eigen::Vector3d g = toGravity(gravity);
              return systemBatch(s, Q, DQ, TAU, "DQ", "TAU", [&](const auto &q, const auto &dq, const auto &tau) {
                  return s.computeJointAccelerations(q, dq, tau, g);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("TAU"), py::arg("gravity") = py::none(),
          "ABA for each row of Q, DQ, TAU (shape (n, dof) each): the accelerations, shape (n, dof). gravity: shape (3,), None for (0, "
          "0, -9.81).");
        system.def(
          "getMassMatrices",
          [](const System &s, py::object q) {
              const auto dof = static_cast<py::ssize_t>(s.getDoF());
              const auto Q = toBatch(q, dof, "Q");
              const py::ssize_t n = Q.shape(0);
              py::array_t<double> out({ n, dof, dof });
              double *o = out.mutable_data();
              py::gil_scoped_release release;
              for (py::ssize_t k = 0; k < n; ++k)
              {
                  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(o + k * dof * dof, dof, dof) =
                    s.getMassMatrix(Eigen::Map<const Eigen::VectorXd>(Q.data() + k * dof, dof));
              }
              return out;
          },
          py::arg("Q"), "The mass matrix for each row of Q (joint positions, shape (n, dof)): shape (n, dof, dof).");
        system.def(
          "__repr__",
          [](const System &s) {
              return "System('" + s.getName() + "', " + std::to_string(s.getLinks().size()) + " links, " + std::to_string(s.getJoints().size()) +
                     " joints" + (s.isFinalized() ? ", " + std::to_string(s.getDoF()) + " moving" : std::string(", not finalized")) + ")";
          },
          "System('name', n links, m joints, k moving).");

        // Robot files
        py::enum_<gafro::InertiaPolicy>(m, "InertiaPolicy", "What the loaders do with a slightly invalid inertia tensor.")
          .value("warn", gafro::InertiaPolicy::warn, "Accept the tensor as written and report a warning (System.getWarnings); the default.")
          .value("strict", gafro::InertiaPolicy::strict, "Refuse the file (as System.finalize does for a system built in code).")
          .value("balance", gafro::InertiaPolicy::balance,
                 "Replace the principal moments by their mean (MuJoCo's balanceinertia) and report a warning.")
          .value("ignore", gafro::InertiaPolicy::ignore,
                 "For kinematics only: any invalid tensor, slight or not, is dropped (the link loads without inertia) with a warning.");
        const auto options = [](gafro::InertiaPolicy inertia) {
            gafro::RobotFileOptions o;
            o.inertia = inertia;
            return o;
        };
        m.def(
          "loadSystem",
          [options](py::object path, gafro::InertiaPolicy inertia) { return gafro::loadSystem<double>(toPath(path, "path"), options(inertia)); },
          py::arg("path"), py::arg("inertia") = gafro::InertiaPolicy::warn,
          "Reads and finalizes a YAML robot file (schema: gafro/robots/README.md). path: a str or os.PathLike; inertia: what to do with "
          "a slightly invalid inertia tensor. RobotFileError (a RuntimeError) with file and line for every problem.");
        m.def(
          "loadSystemFromString",
          [options](const std::string &yaml, const std::string &source, gafro::InertiaPolicy inertia) {
              return gafro::loadSystemFromString<double>(yaml, source, options(inertia));
          },
          py::arg("yaml"), py::arg("source") = "<string>", py::arg("inertia") = gafro::InertiaPolicy::warn,
          "loadSystem from the YAML text `yaml`; `source` names it in error messages.");
        m.def("robotDirectory", &gafro::robotDirectory,
              "The directory of the shipped robot files (panda.yaml, ur5.yaml): $GAFRO_ROBOT_DIRECTORY when set, else the one the CMake "
              "target names, else <prefix>/share/gafro/robots beside the headers; RobotFileError naming the places tried.");
        m.def(
          "toRobotFile", [](py::object s, const std::string &comment) { return gafro::toRobotFile(toSystem(s, "system"), comment); }, py::arg("system"),
          py::arg("comment") = "",
          "The YAML robot file of a system (a System or a Manipulator), as a str; loadSystem (loadSystemFromString) reads it back into "
          "the same system up to rounding. `comment` (without '#') heads the file when given.");
        m.def(
          "saveSystem",
          [](py::object s, py::object path, const std::string &comment) { gafro::saveSystem(toSystem(s, "system"), toPath(path, "path"), comment); },
          py::arg("system"), py::arg("path"), py::arg("comment") = "",
          "Writes toRobotFile(system, comment) to `path` (a str or os.PathLike) atomically: a temporary file beside it, renamed at the "
          "end; RobotFileError naming the path when it cannot.");
#if defined(GAFRO_PYTHON_HAS_URDF)
        const auto urdf_options = [](gafro::InertiaPolicy inertia, bool soft_limits) {
            gafro::RobotFileOptions o;
            o.inertia = inertia;
            o.soft_limits = soft_limits;
            return o;
        };
        m.def(
          "loadSystemFromUrdf",
          [urdf_options](py::object path, gafro::InertiaPolicy inertia, bool soft_limits) {
              return gafro::loadSystemFromUrdf<double>(toPath(path, "path"), urdf_options(inertia, soft_limits));
          },
          py::arg("path"), py::arg("inertia") = gafro::InertiaPolicy::warn, py::arg("soft_limits") = false,
          "A finalized System from a URDF file (mimic joints as followers). path: a str or os.PathLike; inertia: what to do with a "
          "slightly invalid inertia tensor; soft_limits: the joints' <safety_controller> soft ranges (within <limit>) as their "
          "limits. RobotFileError with file and line for every problem.");
        m.def(
          "loadSystemFromUrdfString",
          [urdf_options](const std::string &xml, const std::string &source, gafro::InertiaPolicy inertia, bool soft_limits) {
              return gafro::loadSystemFromUrdfString<double>(xml, source, urdf_options(inertia, soft_limits));
          },
          py::arg("xml"), py::arg("source") = "<string>", py::arg("inertia") = gafro::InertiaPolicy::warn, py::arg("soft_limits") = false,
          "loadSystemFromUrdf from the XML text `xml`; `source` names it in messages (a file name, 'robot_description').");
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

        // Kinematics
        cls.def(
          "getEEMotor",
          [](const Self &s, py::object q) {
              const auto a = joints(*s.impl, q, "q");
              return s.impl->eeMotor(a.data());
          },
          py::arg("q"),
          "The pose (a Motor) of the end-effector frame (the child link of the end-effector joint) in the root frame. q: joint "
          "positions, shape (dof,) (radians, metres for prismatic joints).");
        cls.def(
          "getJointMotor",
          [](const Self &s, int i, py::object q) {
              const auto a = joints(*s.impl, q, "q");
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
          "getEEGeometricJacobian", [](const Self &s, py::object q) { return jacobianOf(*s.impl, q, gafro::ReferenceFrame::world); }, py::arg("q"),
          "getJacobian(q, ReferenceFrame.world), shape (6, dof): column i is the unit screw L_i = M_i B_i ~M_i of joint i.");
        cls.def(
          "getEEFrameJacobian", [](const Self &s, py::object q) { return jacobianOf(*s.impl, q, gafro::ReferenceFrame::local); }, py::arg("q"),
          "getJacobian(q, ReferenceFrame.local), shape (6, dof): columns ~M_ee L_i M_ee.");
        cls.def(
          "getEEAnalyticJacobian",
          [](const Self &s, py::object q) {
              const auto a = joints(*s.impl, q, "q");
              auto out = matrixResult(8, s.impl->dof());
              s.impl->analyticJacobian(a.data(), out.mutable_data());
              return out;
          },
          py::arg("q"),
          "d(end-effector motor coefficients)/dq, rows in Motor.bladeList() order: shape (8, dof). q: joint positions, shape (dof,).");

        // Dynamics
        cls.def(
          "computeJointTorques",
          [](const Self &s, py::object q, py::object dq, py::object ddq, py::object gravity, py::object end_effector_wrench,
             py::object wrenches) -> py::array_t<double> {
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
              const auto a = joints(m, q, "q"), b = joints(m, dq, "dq"), c = joints(m, ddq, "ddq");
              gafro::Wrench<double> storage;
              const auto *w = toWrench(end_effector_wrench, storage);
              py::array_t<double> out(m.dof());
              m.torques(a.data(), b.data(), c.data(), toGravity(gravity), w, out.mutable_data());
              return out;
          },
          py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("gravity") = py::none(), py::arg("end_effector_wrench") = py::none(),
          py::arg("wrenches") = py::none(),
          "Inverse dynamics (RNEA): the joint torques, shape (dof,). q, dq, ddq: joint positions, velocities, accelerations, shape "
          "(dof,); gravity: shape (3,) in the root frame (m/s^2), None for (0, 0, -9.81); end_effector_wrench: a Wrench the "
          "environment applies to the end effector (in its frame, about its origin), or wrenches: {link name: Wrench} on named links "
          "(each in its link frame); not both.");
        cls.def(
          "computeJointAccelerations",
          [](const Self &s, py::object q, py::object dq, py::object tau, py::object gravity, py::object end_effector_wrench,
             py::object wrenches) -> py::array_t<double> {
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
              const auto a = joints(m, q, "q"), b = joints(m, dq, "dq"), c = joints(m, tau, "tau");
              gafro::Wrench<double> storage;
              const auto *w = toWrench(end_effector_wrench, storage);
              py::array_t<double> out(m.dof());
              m.accelerations(a.data(), b.data(), c.data(), toGravity(gravity), w, out.mutable_data());
              return out;
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("gravity") = py::none(), py::arg("end_effector_wrench") = py::none(),
          py::arg("wrenches") = py::none(),
          "Forward dynamics (articulated-body algorithm): the joint accelerations, shape (dof,). q, dq, tau (joint torques): shape "
          "(dof,); gravity, end_effector_wrench and wrenches as for computeJointTorques.");
        cls.def(
          "getMassMatrix",
          [](const Self &s, py::object q) {
              const auto a = joints(*s.impl, q, "q");
              auto out = matrixResult(s.impl->dof(), s.impl->dof());
              s.impl->massMatrix(a.data(), out.mutable_data());
              return out;
          },
          py::arg("q"), "The joint-space inertia matrix (CRBA), shape (dof, dof). q: joint positions, shape (dof,).");

        // Batches: one row of Q per sample, computed in C++ without the GIL.
        cls.def(
          "getEEMotors",
          [](const Self &s, py::object q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { 4, 4 }, [&m](const double *Q, Eigen::Index n, double *o) { m.eeMotors(Q, n, o); });
          },
          py::arg("Q"),
          "The end-effector poses for each row of Q (joint positions, shape (n, dof)) as homogeneous matrices: shape (n, 4, 4).");
        cls.def(
          "getEEMotorCoefficients",
          [](const Self &s, py::object q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { 8 }, [&m](const double *Q, Eigen::Index n, double *o) { m.eeMotorCoefficients(Q, n, o); });
          },
          py::arg("Q"),
          "The end-effector motors for each row of Q (joint positions, shape (n, dof)) as coefficients in Motor.bladeList() order: "
          "shape (n, 8).");
        cls.def(
          "getJacobians", [](const Self &s, py::object q, gafro::ReferenceFrame frame) { return jacobiansOf(*s.impl, q, frame); }, py::arg("Q"),
          py::arg("frame"), "getJacobian(q, frame) for each row q of Q (shape (n, dof)): shape (n, 6, dof).");
        cls.def(
          "getEEGeometricJacobians", [](const Self &s, py::object q) { return jacobiansOf(*s.impl, q, gafro::ReferenceFrame::world); },
          py::arg("Q"), "getEEGeometricJacobian for each row of Q (shape (n, dof)): shape (n, 6, dof).");
        cls.def(
          "getEEFrameJacobians", [](const Self &s, py::object q) { return jacobiansOf(*s.impl, q, gafro::ReferenceFrame::local); }, py::arg("Q"),
          "getEEFrameJacobian for each row of Q (shape (n, dof)): shape (n, 6, dof).");
        cls.def(
          "getEEAnalyticJacobians",
          [](const Self &s, py::object q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { 8, m.dof() }, [&m](const double *Q, Eigen::Index n, double *o) { m.analyticJacobians(Q, n, o); });
          },
          py::arg("Q"), "getEEAnalyticJacobian for each row of Q (shape (n, dof)): shape (n, 8, dof).");
        cls.def(
          "computeJointTorquesBatch",
          [](const Self &s, py::object q, py::object dq, py::object ddq, py::object gravity) {
              const AnyManipulator &m = *s.impl;
              const Eigen::Vector3d g = toGravity(gravity);
              return dynamicsBatch(m, q, dq, ddq, "DQ", "DDQ", [&m, &g](const double *Q, const double *A, const double *B, Eigen::Index n, double *o) {
                  m.torquesBatch(Q, A, B, n, g, o);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("DDQ"), py::arg("gravity") = py::none(),
          "RNEA for each row of Q, DQ, DDQ (shape (n, dof) each), without end-effector wrench: the torques, shape (n, dof). gravity: "
          "shape (3,), None for (0, 0, -9.81).");
        cls.def(
          "computeJointAccelerationsBatch",
          [](const Self &s, py::object q, py::object dq, py::object tau, py::object gravity) {
              const AnyManipulator &m = *s.impl;
              const Eigen::Vector3d g = toGravity(gravity);
              return dynamicsBatch(m, q, dq, tau, "DQ", "TAU", [&m, &g](const double *Q, const double *A, const double *B, Eigen::Index n, double *o) {
                  m.accelerationsBatch(Q, A, B, n, g, o);
              });
          },
          py::arg("Q"), py::arg("DQ"), py::arg("TAU"), py::arg("gravity") = py::none(),
          "ABA for each row of Q, DQ, TAU (shape (n, dof) each), without end-effector wrench: the accelerations, shape (n, dof). "
          "gravity: shape (3,), None for (0, 0, -9.81).");
        cls.def(
          "getMassMatrices",
          [](const Self &s, py::object q) {
              const AnyManipulator &m = *s.impl;
              return batch(m, q, { m.dof(), m.dof() }, [&m](const double *Q, Eigen::Index n, double *o) { m.massMatrices(Q, n, o); });
          },
          py::arg("Q"), "getMassMatrix for each row of Q (shape (n, dof)): shape (n, dof, dof).");
        cls.def(
          "__repr__", [](const Self &s) { return representation(s, "Manipulator"); }, "Manipulator(n joints, end effector 'joint').");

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
