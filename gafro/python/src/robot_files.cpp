// Robot files: the loaders (YAML, and URDF where gafro::urdf is built) and the writers of systems.
#include "bindings.hpp"
#include "system_interface.hpp"

#include <gafro/robot/SystemWriter.hxx>
#if defined(GAFRO_PYTHON_HAS_URDF)
#include <gafro/urdf.hpp>
#endif

namespace gafro_python
{
    namespace
    {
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

        /// The loaders' options of the Python arguments.
        gafro::RobotFileOptions fileOptions(gafro::InertiaPolicy inertia, bool soft_limits = false)
        {
            gafro::RobotFileOptions o;
            o.inertia = inertia;
            o.soft_limits = soft_limits;
            return o;
        }

        /// InertiaPolicy: what the loaders do with a slightly invalid inertia tensor.
        void bindInertiaPolicy(py::module_ &m)
        {
            py::enum_<gafro::InertiaPolicy>(m, "InertiaPolicy", "What the loaders do with a slightly invalid inertia tensor.")
              .value("warn", gafro::InertiaPolicy::warn, "Accept the tensor as written and report a warning (System.getWarnings); the default.")
              .value("strict", gafro::InertiaPolicy::strict, "Refuse the file (as System.finalize does for a system built in code).")
              .value("balance", gafro::InertiaPolicy::balance,
                     "Replace the principal moments by their mean (MuJoCo's balanceinertia) and report a warning.")
              .value("ignore", gafro::InertiaPolicy::ignore,
                     "For kinematics only: any invalid tensor, slight or not, is dropped (the link loads without inertia) with a warning.");
        }

        /// The YAML robot files: loadSystem, loadSystemFromString, robotDirectory, toRobotFile, saveSystem.
        void bindYamlFiles(py::module_ &m)
        {
            m.def(
              "loadSystem",
              [](py::object path, gafro::InertiaPolicy inertia) { return gafro::loadSystem<double>(toPath(path, "path"), fileOptions(inertia)); },
              py::arg("path"), py::arg("inertia") = gafro::InertiaPolicy::warn,
              "Reads and finalizes a YAML robot file (schema: gafro/robots/README.md). path: a str or os.PathLike; inertia: what to do with "
              "a slightly invalid inertia tensor. RobotFileError (a RuntimeError) with file and line for every problem.");
            m.def(
              "loadSystemFromString",
              [](const std::string &yaml, const std::string &source, gafro::InertiaPolicy inertia) {
                  return gafro::loadSystemFromString<double>(yaml, source, fileOptions(inertia));
              },
              py::arg("yaml"), py::arg("source") = "<string>", py::arg("inertia") = gafro::InertiaPolicy::warn,
              "loadSystem from the YAML text `yaml`; `source` names it in error messages.");
            m.def("robotDirectory", &gafro::robotDirectory,
                  "The directory of the shipped robot files (panda.yaml, ur5.yaml): $GAFRO_ROBOT_DIRECTORY when set, else the one the CMake "
                  "target names, else <prefix>/share/gafro/robots beside the headers; RobotFileError naming the places tried.");
            m.def(
              "toRobotFile", [](py::object s, const std::string &comment) { return gafro::toRobotFile(toSystem(s, "system"), comment); },
              py::arg("system"), py::arg("comment") = "",
              "The YAML robot file of a system (a System or a Manipulator), as a str; loadSystem (loadSystemFromString) reads it back into "
              "the same system up to rounding. `comment` (without '#') heads the file when given.");
            m.def(
              "saveSystem",
              [](py::object s, py::object path, const std::string &comment) {
                  gafro::saveSystem(toSystem(s, "system"), toPath(path, "path"), comment);
              },
              py::arg("system"), py::arg("path"), py::arg("comment") = "",
              "Writes toRobotFile(system, comment) to `path` (a str or os.PathLike) atomically: a temporary file beside it, renamed at the "
              "end; RobotFileError naming the path when it cannot.");
        }

        /// The URDF loaders where gafro::urdf is built; has_urdf says whether it is.
        void bindUrdfFiles(py::module_ &m)
        {
#if defined(GAFRO_PYTHON_HAS_URDF)
            m.def(
              "addNamedConfigurationsFromSrdf",
              [](gafro::System<double> &system, py::object path) { gafro::addNamedConfigurationsFromSrdf(system, toPath(path, "path")); },
              py::arg("system"), py::arg("path"),
              "Adds the group states of an SRDF file (MoveIt's named poses) to a finalized System as named configurations; states of one "
              "name in several groups are one configuration. RobotFileError with file and line for every problem.");
            m.def(
              "loadSystemFromUrdf",
              [](py::object path, gafro::InertiaPolicy inertia, bool soft_limits) {
                  return gafro::loadSystemFromUrdf<double>(toPath(path, "path"), fileOptions(inertia, soft_limits));
              },
              py::arg("path"), py::arg("inertia") = gafro::InertiaPolicy::warn, py::arg("soft_limits") = false,
              "A finalized System from a URDF file (mimic joints as followers). path: a str or os.PathLike; inertia: what to do with a "
              "slightly invalid inertia tensor; soft_limits: the joints' <safety_controller> soft ranges (within <limit>) as their "
              "limits. RobotFileError with file and line for every problem.");
            m.def(
              "loadSystemFromUrdfString",
              [](const std::string &xml, const std::string &source, gafro::InertiaPolicy inertia, bool soft_limits) {
                  return gafro::loadSystemFromUrdfString<double>(xml, source, fileOptions(inertia, soft_limits));
              },
              py::arg("xml"), py::arg("source") = "<string>", py::arg("inertia") = gafro::InertiaPolicy::warn, py::arg("soft_limits") = false,
              "loadSystemFromUrdf from the XML text `xml`; `source` names it in messages (a file name, 'robot_description').");
            m.attr("has_urdf") = true;
#else
            m.attr("has_urdf") = false;
#endif
        }
    }  // namespace

    void bindRobotFiles(py::module_ &m)
    {
        bindInertiaPolicy(m);
        bindYamlFiles(m);
        bindUrdfFiles(m);
    }

}  // namespace gafro_python
