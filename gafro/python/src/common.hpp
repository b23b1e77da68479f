// The shared part of the Python module's translation units: the scalar type, the conversions between Python
// values and Eigen, the checks that turn a wrong argument into a ValueError naming it, and the interface of the
// algebra types (bindings.hpp lists the areas). Only double is bound.
//
// pybind11/eigen.h converts between numpy arrays and Eigen values; every unit that passes Eigen values to or from
// Python includes it (through this header), so that all see the same conversions. Arguments are checked first
// (toArray, requireShape: the messages name the argument and its expected and actual shape), then converted.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <gafro/optimization.hpp>

#include <array>
#include <optional>
#include <string>

namespace gafro_python
{
    namespace py = pybind11;

    /// The general multivector of Python: all 32 blades, stored at the index of their bitmask.
    using Full = gafro::MultivectorFromMask<double, 0xFFFFFFFFu>;

    // ------------------------------------------------------------------------------------------------
    // Arguments

    /// A description of what a Python value is, for messages: "an array of shape (3, 4) and dtype int64",
    /// "a str", "a Point".
    std::string describe(py::handle value);

    /// The value as a C-contiguous float64 array. Any numeric array or sequence is accepted (booleans, integers,
    /// floats); anything else (strings, objects, complex numbers) is a ValueError naming `argument`.
    py::array_t<double, py::array::c_style> toArray(py::handle value, const char *argument);

    /// "(3,)", "(n, 7)": a shape for messages; -1 stands for any extent and is written as `any`.
    std::string shapeText(const std::vector<py::ssize_t> &shape, const char *any = "n");

    /// Throws a ValueError naming `argument` unless the array has the shape (-1: any extent).
    void requireShape(const py::array &array, const std::vector<py::ssize_t> &shape, const char *argument);

    /// A number (Python or numpy scalar, or a 0-d array); a ValueError naming `argument` otherwise.
    double toScalar(py::handle value, const char *argument);

    /// The number when the value is one (bool excluded, so that flags are not taken for factors); else empty.
    std::optional<double> asScalar(py::handle value);

    /// A fixed-size vector or matrix from a sequence or array of exactly that shape (vectors: (R,)).
    template <int R, int C = 1>
    Eigen::Matrix<double, R, C> toEigen(py::handle value, const char *argument)
    {
        const auto array = toArray(value, argument);
        if constexpr (C == 1)
        {
            requireShape(array, { R }, argument);
        }
        else
        {
            requireShape(array, { R, C }, argument);
        }
        // The shape fits (checked above, with the message that names the argument): pybind11/eigen.h copies the values.
        return array.cast<Eigen::Matrix<double, R, C>>();
    }

    /// A vector of the given size (-1: any size).
    Eigen::VectorXd toVectorX(py::handle value, Eigen::Index size, const char *argument);

    // ------------------------------------------------------------------------------------------------
    // Results: pybind11/eigen.h returns an Eigen value as a new numpy array that owns a copy of it

    /// A result in the layout of numpy's arrays: a vector as it is (a 1-D array of shape (n,)), a matrix row-major (a
    /// C-ordered 2-D array, as numpy creates them), evaluated from any expression. Eigen's column-major default would
    /// return Fortran-ordered arrays; a row vector would become 1-D, so it is refused.
    template <class D>
    auto numpyOrder(const Eigen::MatrixBase<D> &m)
    {
        static_assert(D::RowsAtCompileTime != 1 || D::ColsAtCompileTime == 1, "numpyOrder: a row vector would be returned as a 1-D array");
        if constexpr (D::ColsAtCompileTime == 1)
        {
            return Eigen::Matrix<double, D::RowsAtCompileTime, 1>(m);
        }
        else
        {
            return Eigen::Matrix<double, D::RowsAtCompileTime, D::ColsAtCompileTime, Eigen::RowMajor>(m);
        }
    }

    /// A number as the representations print it (6 significant digits, no negative zero).
    std::string number(double value);
    /// "(1, 2, 3)".
    std::string tuple(const Eigen::Vector3d &v);

    // ------------------------------------------------------------------------------------------------
    // The algebra types: each bound type converts to and from the general multivector.

    template <class X>
    Full toFull(const X &x)
    {
        Full f;
        constexpr auto list = X::bladeList();
        for (int k = 0; k < X::size; ++k)
        {
            f.vector()(list[k]) = x.vector()(k);
        }
        return f;
    }

    /// The blades of a multivector outside `mask` that are not zero (relative to its largest coefficient, at
    /// the rounding level); empty when it fits.
    std::string bladesOutside(const Full &f, gafro::BladeMask mask);

    /// A multivector as the type X: a ValueError naming the blades X does not store, where they are not zero.
    template <class X>
    X fromFull(const Full &f, const char *type_name)
    {
        const std::string outside = bladesOutside(f, X::blade_mask);
        if (!outside.empty())
        {
            throw py::value_error(std::string(type_name) + ": the multivector has the blades " + outside + ", which a " + type_name +
                                  " does not store");
        }
        X x;
        constexpr auto list = X::bladeList();
        for (int k = 0; k < X::size; ++k)
        {
            x.vector()(k) = f.vector()(list[k]);
        }
        return x;
    }

    /// What the shared interface of the algebra classes needs of each bound type (see defineMultivectorInterface).
    struct AlgebraType
    {
        std::string name;  // "Point", "Motor.Generator"
        gafro::BladeMask mask = 0;
        int size = 0;
        std::array<int, 32> blades{};  // in storage order
        double *(*data)(py::handle) = nullptr;
        py::object (*create)(const double *) = nullptr;
        std::string (*representation)(py::handle) = nullptr;  // nullptr: the coefficients
    };

    /// Registers a bound algebra type, so that every product and conversion accepts it.
    void registerAlgebraType(py::handle cls, const AlgebraType *type);

    /// The bound algebra type of a value (its class or a base of it); nullptr for other values.
    const AlgebraType *algebraType(py::handle value);

    /// The value as a general multivector when it is one of the bound algebra types; else empty.
    std::optional<Full> asFull(py::handle value);

    /// Defines the interface every algebra class shares (compiled once, in multivector_interface.cpp): vector() (a
    /// numpy view), fromVector, bladeList, get/set and indexing by blade, reverse, inverse, dual, grade, norms,
    /// normalized, the products with every other bound type and with numbers, repr, str and pickling.
    void defineMultivectorInterface(py::handle cls, const AlgebraType &type);

    /// Defines apply(X) = V X ~V for every bound X on a versor class (through the general multivector; the types
    /// that need speed add their own overloads before it).
    void defineGenericApply(py::handle cls);

    /// The coefficients as C++ prints them: "1 + 0.5 e12 - 2 e3i".
    std::string coefficientText(const double *coefficients, const AlgebraType &type);

    /// The blade (bitmask) that a blade name ("e12", "scalar") or an integer names; a ValueError otherwise.
    int toBlade(py::handle value, const char *argument);

    /// The operations of two general multivectors (compiled once, in algebra.cpp).
    enum class Operation
    {
        geometric,
        outer,
        inner,
        left_contraction,
        right_contraction,
        sum,
        difference
    };

    Full combine(Operation operation, const Full &a, const Full &b);
    Full dualOf(const Full &x);
    /// The part of grade g (0 to 5).
    Full gradePart(const Full &x, int g);

}  // namespace gafro_python
