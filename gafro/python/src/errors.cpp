// The exceptions: how C++'s exceptions arrive in Python, and the Python classes of gafro's own.
#include "bindings.hpp"

namespace gafro_python
{
    void bindErrors(py::module_ &m)
    {
        // Invalid arguments (std::invalid_argument, std::domain_error, std::out_of_range) are ValueErrors; every other C++
        // exception a RuntimeError (pybind11's default). The message is C++'s.
        py::register_exception_translator([](std::exception_ptr error) {
            try
            {
                if (error)
                {
                    std::rethrow_exception(error);
                }
            }
            catch (const std::invalid_argument &e)
            {
                PyErr_SetString(PyExc_ValueError, e.what());
            }
            catch (const std::domain_error &e)
            {
                PyErr_SetString(PyExc_ValueError, e.what());
            }
            catch (const std::out_of_range &e)
            {
                PyErr_SetString(PyExc_ValueError, e.what());
            }
        });
        // Registered after the translator above, so tried before it: the robot errors have Python classes of their own.
        // gafro::SystemError is RobotSystemError in Python, where SystemError is a builtin (the interpreter's internal error).
        py::register_exception<gafro::SystemError>(m, "RobotSystemError", PyExc_ValueError).attr("__doc__") =
          "A ValueError raised by System.finalize for an invalid system, and by a System for a name it does not have; the message "
          "names the element and the problem.";
        py::register_exception<gafro::RobotFileError>(m, "RobotFileError", PyExc_RuntimeError).attr("__doc__") =
          "A RuntimeError for a robot file that cannot be used: the message starts with `file:line: ` and names the element, the key and "
          "what was expected.";
        py::register_exception<gafro::SingularMassMatrixError>(m, "SingularMassMatrixError", PyExc_ValueError).attr("__doc__") =
          "A ValueError raised by forward dynamics when the mass matrix is singular: a joint moves a body that has no inertia along the "
          "joint's axis; the message names the joint and its link.";
    }

}  // namespace gafro_python
