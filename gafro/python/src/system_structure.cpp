// The structure of systems: joint types, inertias, joints and their limits, links and their visuals, kinematic chains,
// and the class System (building, validating, querying; its dynamics are in system_dynamics.cpp).
#include "bindings.hpp"
#include "system_interface.hpp"

namespace gafro_python
{
    namespace
    {
        using System = gafro::System<double>;
        using Link = gafro::Link<double>;
        using Joint = gafro::Joint<double>;
        using Inertia = gafro::Inertia<double>;
        using Limits = gafro::JointLimits<double>;

        /// JointType and its names.
        void bindJointType(py::module_ &m)
        {
            py::enum_<gafro::JointType>(m, "JointType", "How a joint moves its child link, like a URDF joint's type.")
              .value("fixed", gafro::JointType::fixed, "No motion: the child link is rigidly attached.")
              .value("revolute", gafro::JointType::revolute, "A rotation about the joint axis within the limits (radians).")
              .value("continuous", gafro::JointType::continuous, "A rotation about the joint axis without position limits (radians).")
              .value("prismatic", gafro::JointType::prismatic, "A translation along the joint axis (metres).");
            m.def(
              "toString", [](gafro::JointType t) { return std::string(gafro::toString(t)); }, py::arg("type"),
              "The name of a joint type: 'fixed', 'revolute', 'continuous' or 'prismatic'.");
        }

        /// Inertia: mass, centre of mass and inertia tensor of a body.
        void bindInertia(py::module_ &m)
        {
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
              "centerOfMass", [](const Inertia &i) { return numpyOrder(i.centerOfMass()); },
              "The centre of mass c in the body frame, shape (3,) (metres).");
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
                  const char *severity = d.severity == gafro::InertiaDiagnosis::Severity::valid    ? "valid"
                                         : d.severity == gafro::InertiaDiagnosis::Severity::slight ? "slight"
                                                                                                   : "invalid";
                  return py::make_tuple(severity, d.problem);
              },
              "('valid' | 'slight' | 'invalid', the problem): a slight violation of positive semi-definiteness or the triangle inequality.");
            inertia.def("balanced", &Inertia::balanced,
                        "The principal moments replaced by their mean where they are invalid (MuJoCo's balanceinertia).");
            inertia.def(
              "__add__", [](const Inertia &a, const Inertia &b) { return a + b; }, py::arg("other"), py::is_operator(),
              "Two rigidly joined bodies described in one frame: other is an Inertia in the same frame.");
            inertia.def(
              "__repr__", [](const Inertia &i) { return "Inertia(mass " + number(i.mass()) + ", center of mass " + tuple(i.centerOfMass()) + ")"; },
              "Inertia(mass m, center of mass (x, y, z)).");
        }

        /// JointLimits: position, velocity and effort limits.
        void bindJointLimits(py::module_ &m)
        {
            py::class_<Limits> limits(m, "JointLimits",
                                      "The limits of a joint: position (radians, or metres for a prismatic joint), velocity and effort; "
                                      "infinite when absent.");
            limits.def(
              py::init([](py::object lower, py::object upper, py::object velocity, py::object effort) {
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
        }

        /// Joint and its kinds (FixedJoint, RevoluteJoint, ContinuousJoint, PrismaticJoint).
        void bindJoints(py::module_ &m)
        {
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
              [](Joint &j, const std::string &master, double multiplier, double offset) {
                  j.setMimic(gafro::JointMimic<double>{ master, multiplier, offset });
              },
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
        }

        /// LinkVisual, Link and KinematicChain.
        void bindLinks(py::module_ &m)
        {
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
            chain.def("getJoints", &gafro::KinematicChain<double>::getJoints,
                      "The names of all joints from the root to the tip, fixed ones included.");
            chain.def("getMovingJoints", &gafro::KinematicChain<double>::getMovingJoints, "The names of the moving joints of the chain, root first.");
        }

        /// The class System: building, validating and querying a tree of links and joints.
        py::class_<System> bindSystemClass(py::module_ &m)
        {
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
            system.def("setNamedConfiguration", &System::setNamedConfiguration, py::arg("name"), py::arg("positions"),
                       "Names a configuration (after finalize()): positions is a dict {joint: position} of independent moving joints, each "
                       "within its limits; RobotSystemError naming a joint that does not exist, does not move, follows another or is out of "
                       "its limits. Setting a name again replaces it.");
            system.def(
              "withJointsFixed",
              [](const System &s, const std::vector<std::string> &joints, py::object q) {
                  return s.withJointsFixed(joints, toVectorX(q, s.getDoF(), "q"));
              },
              py::arg("joints"), py::arg("q"),
              "A finalized copy with the named moving joints fixed at their positions for q (followers of a fixed joint fixed with it). "
              "joints: a list of names; q: joint positions, shape (dof,); RobotSystemError for a joint that does not exist or does not move.");
            system.def(
              "__repr__",
              [](const System &s) {
                  return "System('" + s.getName() + "', " + std::to_string(s.getLinks().size()) + " links, " + std::to_string(s.getJoints().size()) +
                         " joints" + (s.isFinalized() ? ", " + std::to_string(s.getDoF()) + " moving" : std::string(", not finalized")) + ")";
              },
              "System('name', n links, m joints, k moving).");
            return system;
        }
    }  // namespace

    py::class_<gafro::System<double>> bindSystemStructure(py::module_ &m)
    {
        bindJointType(m);
        bindInertia(m);
        bindJointLimits(m);
        bindJoints(m);
        bindLinks(m);
        auto system = bindSystemClass(m);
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
        return system;
    }

}  // namespace gafro_python
