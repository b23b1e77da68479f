// The checks and conversions of arguments that every area of the bindings uses (a wrong argument is a ValueError or a
// TypeError whose message names it), and the texts of numbers in messages and representations.
#include "common.hpp"

#include <sstream>

namespace gafro_python
{
    std::string describe(py::handle value)
    {
        if (py::isinstance<py::array>(value))
        {
            const auto array = py::reinterpret_borrow<py::array>(value);
            std::vector<py::ssize_t> shape(array.shape(), array.shape() + array.ndim());
            return "an array of shape " + shapeText(shape) + " and dtype " + py::str(array.dtype()).cast<std::string>();
        }
        return std::string("a ") + Py_TYPE(value.ptr())->tp_name;
    }

    py::array_t<double, py::array::c_style> toArray(py::handle value, const char *argument)
    {
        using Array = py::array_t<double, py::array::c_style>;
        // The common case first: a C-contiguous float64 array is used as it is.
        if (py::isinstance<Array>(value))
        {
            auto array = py::reinterpret_borrow<py::array>(value);
            if (array.flags() & py::array::c_style)
            {
                return py::reinterpret_borrow<Array>(value);
            }
        }
        py::array array;
        if (py::isinstance<py::array>(value))
        {
            array = py::reinterpret_borrow<py::array>(value);
        }
        else
        {
            // Sequences (lists, tuples, numbers) become arrays of their natural dtype, which is checked below.
            array = py::array::ensure(value);
            if (!array)
            {
                throw py::value_error(std::string(argument) + ": expected an array of numbers, got " + describe(value));
            }
        }
        const char kind = array.dtype().kind();
        if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')
        {
            throw py::value_error(
              std::string(argument) + ": expected an array of numbers, got " +
              (py::isinstance<py::array>(value) ? describe(value) : describe(value) + " (dtype " + py::str(array.dtype()).cast<std::string>() + ")"));
        }
        return Array::ensure(array);
    }

    std::string shapeText(const std::vector<py::ssize_t> &shape, const char *any)
    {
        std::string s = "(";
        for (std::size_t k = 0; k < shape.size(); ++k)
        {
            s += (k ? ", " : "") + (shape[k] < 0 ? std::string(any) : std::to_string(shape[k]));
        }
        return s + (shape.size() == 1 ? ",)" : ")");
    }

    void requireShape(const py::array &array, const std::vector<py::ssize_t> &shape, const char *argument)
    {
        bool fits = array.ndim() == static_cast<py::ssize_t>(shape.size());
        for (std::size_t k = 0; fits && k < shape.size(); ++k)
        {
            fits = shape[k] < 0 || array.shape(static_cast<py::ssize_t>(k)) == shape[k];
        }
        if (!fits)
        {
            std::vector<py::ssize_t> actual(array.shape(), array.shape() + array.ndim());
            throw py::value_error(std::string(argument) + ": expected shape " + shapeText(shape) + ", got shape " + shapeText(actual));
        }
    }

    std::optional<double> asScalar(py::handle value)
    {
        if (PyBool_Check(value.ptr()))
        {
            return std::nullopt;
        }
        if (PyFloat_Check(value.ptr()))
        {
            return PyFloat_AS_DOUBLE(value.ptr());
        }
        if (PyLong_Check(value.ptr()))
        {
            const double d = PyLong_AsDouble(value.ptr());
            if (d == -1.0 && PyErr_Occurred())
            {
                throw py::error_already_set();
            }
            return d;
        }
        // numpy scalars (np.float32(1), np.int64(2)) and 0-d arrays of numbers.
        if (py::isinstance<py::array>(value) || PyObject_HasAttrString(value.ptr(), "dtype"))
        {
            const auto array = py::array::ensure(value);
            if (array && array.ndim() == 0)
            {
                const char kind = array.dtype().kind();
                if (kind == 'i' || kind == 'u' || kind == 'f')
                {
                    return py::array_t<double, py::array::forcecast>::ensure(array).data()[0];
                }
            }
        }
        return std::nullopt;
    }

    double toScalar(py::handle value, const char *argument)
    {
        if (const auto scalar = asScalar(value))
        {
            return *scalar;
        }
        throw py::value_error(std::string(argument) + ": expected a number, got " + describe(value));
    }

    Eigen::VectorXd toVectorX(py::handle value, Eigen::Index size, const char *argument)
    {
        const auto array = toArray(value, argument);
        requireShape(array, { static_cast<py::ssize_t>(size) }, argument);
        return array.cast<Eigen::VectorXd>();
    }

    std::string number(double value)
    {
        if (value == 0.0)
        {
            value = 0.0;  // no "-0"
        }
        std::ostringstream s;
        s << value;
        return s.str();
    }

    std::string tuple(const Eigen::Vector3d &v)
    {
        return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
    }

    int toBlade(py::handle value, const char *argument)
    {
        if (py::isinstance<py::str>(value))
        {
            const std::string name = value.cast<std::string>();
            for (int b = 0; b < gafro::blades::count; ++b)
            {
                if (gafro::bladeName(b) == name || (b == 0 && name == "1"))
                {
                    return b;
                }
            }
            throw py::value_error(std::string(argument) + ": '" + name + "' is no blade name (scalar, e0, e1, e2, e3, ei, e12, ..., e0123i)");
        }
        if (PyLong_Check(value.ptr()) && !PyBool_Check(value.ptr()))
        {
            const long b = PyLong_AsLong(value.ptr());
            if (b >= 0 && b < gafro::blades::count)
            {
                return static_cast<int>(b);
            }
            throw py::value_error(std::string(argument) + ": blade " + std::to_string(b) + " is not in [0, 31]");
        }
        throw py::value_error(std::string(argument) + ": expected a blade bitmask (0 to 31) or name ('e12'), got " + describe(value));
    }

}  // namespace gafro_python
