// The read-only interface of a System, shared by the Python classes System and Manipulator (a Manipulator is a
// System in C++; in Python it offers the same calls), and the conversions of arguments the robot areas share.
#pragma once

#include "common.hpp"
#include "manipulator.hpp"

namespace gafro_python
{
    /// The System's structure on `cls`: names, joints, links, flags and chains; `get(self)` gives the System.
    template <class Cls, class Get>
    void defineSystemQueries(Cls &cls, Get get)
    {
        using Self = typename Cls::type;
        cls.def(
          "getName", [get](const Self &s) { return get(s).getName(); }, "The system's name.");
        cls.def(
          "getDoF", [get](const Self &s) { return get(s).getDoF(); }, "The number of independent moving joints (followers excluded).");
        cls.def(
          "getJointNames", [get](const Self &s) { return get(s).getJointNames(); }, "The moving joints, in the order of joint vectors.");
        cls.def(
          "getMovingJointNames", [get](const Self &s) { return get(s).getMovingJointNames(); },
          "Every moving joint, followers (mimic joints) included: the order of getMovingJointPositions.");
        cls.def(
          "hasFollowers", [get](const Self &s) { return get(s).hasFollowers(); }, "Whether some moving joint follows another (mimic).");
        cls.def(
          "getWarnings", [get](const Self &s) { return get(s).getWarnings(); },
          "What the loader accepted with a warning (slightly invalid inertias), each naming file, line and link.");
        cls.def(
          "getLinks", [get](const Self &s) { return get(s).getLinks(); }, "Copies of the links, in the system's order.");
        cls.def(
          "getJoints", [get](const Self &s) { return get(s).getJoints(); }, "Copies of the joints, in the system's order.");
        cls.def(
          "getLink", [get](const Self &s, const std::string &name) { return get(s).getLink(name); }, py::arg("name"),
          "A copy of the link named `name`; RobotSystemError when there is none.");
        cls.def(
          "getJoint", [get](const Self &s, const std::string &name) { return get(s).getJoint(name); }, py::arg("name"),
          "A copy of the joint named `name`; RobotSystemError when there is none.");
        cls.def(
          "hasLink", [get](const Self &s, const std::string &name) { return get(s).hasLink(name); }, py::arg("name"),
          "Whether the system has a link named `name`.");
        cls.def(
          "hasJoint", [get](const Self &s, const std::string &name) { return get(s).hasJoint(name); }, py::arg("name"),
          "Whether the system has a joint named `name`.");
        cls.def(
          "getRootLink", [get](const Self &s) { return get(s).getRootLink(); }, "The name of the root link (after finalize()).");
        cls.def(
          "isFinalized", [get](const Self &s) { return get(s).isFinalized(); }, "Whether finalize() has validated the system.");
        cls.def(
          "getKinematicChain", [get](const Self &s, const std::string &name) { return get(s).getKinematicChain(name); }, py::arg("name"),
          "The KinematicChain registered under `name` (addKinematicChain).");
        cls.def(
          "getNamedConfigurationNames", [get](const Self &s) { return get(s).getNamedConfigurationNames(); },
          "The names of the named configurations (the robot file's `configurations`, an SRDF's group states), sorted.");
        cls.def(
          "hasNamedConfiguration", [get](const Self &s, const std::string &name) { return get(s).hasNamedConfiguration(name); }, py::arg("name"),
          "Whether there is a named configuration `name` (such as 'ready').");
        cls.def(
          "getNamedConfiguration", [get](const Self &s, const std::string &name) { return numpyOrder(get(s).getNamedConfiguration(name)); },
          py::arg("name"),
          "The joint vector of the named configuration `name`, shape (getDoF(),) in the order of getJointNames(): the joints it gives at "
          "their positions, the others at 0 clamped into their limits; RobotSystemError naming the nearest name when there is none.");
        cls.def(
          "getNamedConfigurations", [get](const Self &s) { return get(s).getNamedConfigurations(); },
          "Every named configuration as given: a dict {name: {joint: position}}.");
    }

    /// The System's kinematics on `cls`: the positions of all moving joints, the coupling of followers, the poses of
    /// links; `get(self)` gives the System.
    template <class Cls, class Get>
    void defineSystemKinematics(Cls &cls, Get get)
    {
        using Self = typename Cls::type;
        cls.def(
          "getMovingJointPositions",
          [get](const Self &s, py::object q) {
              const auto &system = get(s);
              return numpyOrder(system.getMovingJointPositions(toVectorX(q, system.getDoF(), "q")));
          },
          py::arg("q"),
          "The positions of every moving joint (followers at multiplier * q_master + offset) for the independent q (shape (dof,)), in "
          "the order of getMovingJointNames().");
        cls.def(
          "getCouplingMatrix", [get](const Self &s) { return numpyOrder(get(s).getCouplingMatrix()); },
          "G, shape (len(getMovingJointNames()), dof): the velocities of all moving joints are G dq.");
        cls.def(
          "computeLinkMotor",
          [get](const Self &s, const std::string &link, py::object q) {
              const auto &system = get(s);
              return system.computeLinkMotor(link, toVectorX(q, system.getDoF(), "q"));
          },
          py::arg("link"), py::arg("q"),
          "The pose (a Motor) of the frame of the link named `link` in the root frame. q: joint positions, shape (dof,).");
        cls.def(
          "computeLinkMotors",
          [get](const Self &s, py::object q) {
              const auto &system = get(s);
              return system.computeLinkMotors(toVectorX(q, system.getDoF(), "q"));
          },
          py::arg("q"), "The poses (Motors) of all links in the root frame, in the order of getLinks(). q: joint positions, shape (dof,).");
        cls.def(
          "getLinkPlacement",
          [get](const Self &s, const std::string &link) {
              const auto [body, motor] = get(s).getLinkPlacement(link);
              return py::make_tuple(body, motor);
          },
          py::arg("link"),
          "(body, pose): the moving body the link named `link` belongs to (an int; -1: the fixed base) and its pose (a Motor) in that "
          "body's frame.");
    }

    /// Defines the System calls on `cls` (a System's or a Manipulator's class); `get(self)` gives the System.
    template <class Cls, class Get>
    void defineSystemInterface(Cls &cls, Get get)
    {
        defineSystemQueries(cls, get);
        defineSystemKinematics(cls, get);
    }

    /// A System, or the System of a Manipulator; a TypeError naming `argument` otherwise.
    inline const gafro::System<double> &toSystem(py::handle value, const char *argument)
    {
        if (py::isinstance<gafro::System<double>>(value))
        {
            return py::cast<const gafro::System<double> &>(value);
        }
        if (py::isinstance<PyManipulator>(value))
        {
            return py::cast<const PyManipulator &>(value).impl->system();
        }
        throw py::type_error(std::string(argument) + ": expected a System or a Manipulator, got " + describe(value));
    }

    /// n x `columns` rows of joint values (n any), as a C-contiguous float64 array.
    inline py::array_t<double, py::array::c_style> toBatch(py::handle value, py::ssize_t columns, const char *argument)
    {
        auto array = toArray(value, argument);
        requireShape(array, { -1, columns }, argument);
        return array;
    }

    /// Throws a ValueError unless the batches have the same number of rows.
    inline void requireSameRows(const py::array &a, const char *a_name, const py::array &b, const char *b_name)
    {
        if (a.shape(0) != b.shape(0))
        {
            throw py::value_error(std::string(b_name) + ": expected " + std::to_string(a.shape(0)) + " rows, as " + a_name + " has, got " +
                                  std::to_string(b.shape(0)));
        }
    }

    /// The named link wrenches argument: None, or a dict {link name: Wrench}.
    inline std::map<std::string, gafro::Wrench<double>> toWrenches(py::handle wrenches)
    {
        if (wrenches.is_none())
        {
            return {};
        }
        if (!py::isinstance<py::dict>(wrenches))
        {
            throw py::type_error("wrenches: expected a dict {link name: Wrench}, got " + describe(wrenches));
        }
        std::map<std::string, gafro::Wrench<double>> out;
        for (const auto &[link, wrench] : py::reinterpret_borrow<py::dict>(wrenches))
        {
            if (!py::isinstance<py::str>(link) || !py::isinstance<gafro::Wrench<double>>(wrench))
            {
                throw py::type_error("wrenches: expected a dict {link name: Wrench}, got an entry " + describe(link) + ": " + describe(wrench));
            }
            out[link.cast<std::string>()] = wrench.cast<gafro::Wrench<double>>();
        }
        return out;
    }

    /// The gravity argument: None for the default (0, 0, -9.81), else a 3-vector.
    inline Eigen::Vector3d toGravity(py::handle gravity)
    {
        if (gravity.is_none())
        {
            return Eigen::Vector3d(0, 0, -9.81);
        }
        return toEigen<3>(gravity, "gravity");
    }

    /// A joint vector of the manipulator's size, as an array that stays alive while its data is used.
    inline py::array_t<double, py::array::c_style> jointArgument(const AnyManipulator &m, py::handle value, const char *argument)
    {
        auto array = toArray(value, argument);
        requireShape(array, { m.dof() }, argument);
        return array;
    }

    /// A new (rows, cols) array for a result the manipulator writes.
    inline py::array_t<double> matrixResult(py::ssize_t rows, py::ssize_t cols)
    {
        return py::array_t<double>({ rows, cols });
    }

    /// A batch function over rows of Q: `shape` is the shape of one result, `f(q, n, out)` fills them.
    template <class F>
    py::array_t<double> manipulatorBatch(const AnyManipulator &m, py::handle q, std::vector<py::ssize_t> shape, F f)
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

}  // namespace gafro_python
