// The Python class of a bound multivector type: the shared interface (defineMultivectorInterface, compiled once)
// and what the type adds (its constructors and accessors, defined by the caller on the returned class).
//
// Linear operations keep the type (x * 2, -x, x + y of one type); products of different types, outer and inner
// products are general multivectors, except where a type adds its own (the versor groups, see versors.cpp).
#pragma once

#include "common.hpp"

namespace gafro_python
{
    /// The representation function of X, when it has one.
    template <class X>
    struct Representation
    {
        static inline std::string (*function)(const X &) = nullptr;
    };

    template <class X>
    std::string defaultRepresentation(const X &x, const char *name)
    {
        AlgebraType t;
        t.size = X::size;
        const auto list = X::bladeList();
        std::copy(list.begin(), list.end(), t.blades.begin());
        return std::string(name) + "(" + coefficientText(x.vector().data(), t) + ")";
    }

    template <class X, class... Options>
    py::class_<X, Options...> defineMultivectorClass(py::handle scope, const char *name, const char *doc,
                                                     std::string (*representation)(const X &) = nullptr)
    {
        py::class_<X, Options...> cls(scope, name, doc);
        static AlgebraType type;
        type.name = py::hasattr(scope, "__qualname__") && !py::isinstance<py::module_>(scope)
                      ? py::str(scope.attr("__qualname__")).cast<std::string>() + "." + name
                      : std::string(name);
        type.mask = X::blade_mask;
        type.size = X::size;
        const auto list = X::bladeList();
        std::copy(list.begin(), list.end(), type.blades.begin());
        type.data = [](py::handle h) { return py::cast<X &>(h).vector().data(); };
        type.create = [](const double *coefficients) {
            X x;
            std::copy(coefficients, coefficients + X::size, x.vector().data());
            return py::cast(std::move(x));
        };
        Representation<X>::function = representation;
        if (representation)
        {
            type.representation = [](py::handle h) { return Representation<X>::function(py::cast<const X &>(h)); };
        }
        registerAlgebraType(cls, &type);
        defineMultivectorInterface(cls, type);
        return cls;
    }

    /// The constructor from another bound type (through the general multivector: a ValueError when it has blades
    /// this type does not store) or, for anything else, from `fallback` (a position, a matrix, ...).
    template <class X, class Fallback>
    X constructFrom(py::handle value, const char *type_name, Fallback fallback)
    {
        if (const auto full = asFull(value))
        {
            return fromFull<X>(*full, type_name);
        }
        return fallback(value);
    }

    /// A generator argument (versors.cpp, screws.cpp): the generator type itself, a multivector with its blades, or its
    /// coefficients as an array.
    template <class G>
    G toGenerator(py::handle value, const char *argument)
    {
        if (py::isinstance<G>(value))
        {
            return py::cast<const G &>(value);
        }
        if (const auto full = asFull(value))
        {
            return fromFull<G>(*full, argument);
        }
        G g;
        g.vector() = toEigen<G::size>(value, argument);
        return g;
    }

}  // namespace gafro_python
