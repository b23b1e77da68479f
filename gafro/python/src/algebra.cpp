// The general multivector (all 32 blades), the blades and the products of general multivectors. Every product of two
// different bound types goes through here, so the 32 x 32 product tables are compiled once (the methods every class
// shares are in multivector_interface.cpp).
#include "bindings.hpp"
#include <algorithm>

#include <cmath>
#include <sstream>

namespace gafro_python
{
    Full combine(Operation operation, const Full &a, const Full &b)
    {
        switch (operation)
        {
            case Operation::geometric:
                return Full(a * b);
            case Operation::outer:
                return Full(a ^ b);
            case Operation::inner:
                return Full(a | b);
            case Operation::left_contraction:
                return Full(gafro::leftContraction(a, b));
            case Operation::right_contraction:
                return Full(gafro::rightContraction(a, b));
            case Operation::sum:
                return Full(a.vector() + b.vector());
            case Operation::difference:
                return Full(a.vector() - b.vector());
        }
        throw std::logic_error("combine: unknown operation");
    }

    Full dualOf(const Full &x)
    {
        return Full(x.dual());
    }

    Full gradePart(const Full &x, int g)
    {
        if (g < 0 || g > 5)
        {
            throw py::value_error("grade: g = " + std::to_string(g) + " is not a grade of the algebra (0 to 5)");
        }
        Full out;
        for (int b = 0; b < gafro::blades::count; ++b)
        {
            if (gafro::grade(b) == g)
            {
                out.vector()(b) = x.vector()(b);
            }
        }
        return out;
    }

    std::string coefficientText(const double *coefficients, const AlgebraType &type)
    {
        // The format of gafro's operator<< for multivectors.
        std::ostringstream s;
        bool first = true;
        for (int k = 0; k < type.size; ++k)
        {
            const double c = coefficients[k];
            if (c == 0)
            {
                continue;
            }
            if (!first)
            {
                s << (c < 0 ? " - " : " + ");
            }
            else if (c < 0)
            {
                s << "-";
            }
            s << std::abs(c);
            if (type.blades[k] != gafro::blades::scalar)
            {
                s << " " << gafro::bladeName(type.blades[k]);
            }
            first = false;
        }
        if (first)
        {
            s << "0";
        }
        return s.str();
    }

    namespace
    {
        Full requireMultivector(py::handle value, const char *argument)
        {
            if (const auto full = asFull(value))
            {
                return *full;
            }
            throw py::type_error(std::string(argument) + ": expected a multivector (Multivector, Point, Motor, ...), got " + describe(value));
        }

        Full construct(py::handle value)
        {
            if (const auto full = asFull(value))
            {
                return *full;
            }
            if (py::isinstance<py::dict>(value))
            {
                Full f;
                for (const auto &[blade, coefficient] : py::reinterpret_borrow<py::dict>(value))
                {
                    f.vector()(toBlade(blade, "blade")) = toScalar(coefficient, "coefficient");
                }
                return f;
            }
            if (const auto scalar = asScalar(value))
            {
                Full f;
                f.vector()(0) = *scalar;
                return f;
            }
            Full f;
            f.vector() = toEigen<32>(value, "coefficients");
            return f;
        }

        /// The submodule blades (the bitmasks by name), bladeName and grade.
        void bindBlades(py::module_ &m)
        {
            auto blades = m.def_submodule("blades", "The blades as bitmasks of the null basis: e0 = 1, e1 = 2, e2 = 4, e3 = 8, ei = 16; "
                                                    "a blade is the outer product of its vectors in ascending order.");
            for (int b = 0; b < gafro::blades::count; ++b)
            {
                blades.attr(gafro::bladeName(b).c_str()) = b;
            }
            blades.attr("count") = gafro::blades::count;

            m.def("bladeName", &gafro::bladeName, py::arg("blade"),
                  "The name of a blade: 'scalar', 'e0', 'e12', ..., 'e0123i'. blade: its bitmask, 0 to 31 (gafro.blades.e12).");
            m.def(
              "grade", [](py::object blade) { return gafro::grade(toBlade(blade, "blade")); }, py::arg("blade"),
              "The grade of a blade (the number of its basis vectors). blade: a bitmask (0 to 31) or a name ('e12').");
        }

        /// The class Multivector: all 32 blades, indexed by their bitmask.
        void bindMultivectorClass(py::module_ &m)
        {
            py::class_<Full> cls(m, "Multivector",
                                 "A general multivector: all 32 blades of conformal geometric algebra G(4,1), indexed by their bitmask. Every bound "
                                 "type converts to it.");
            static AlgebraType type;
            type.name = "Multivector";
            type.mask = Full::blade_mask;
            type.size = Full::size;
            for (int b = 0; b < 32; ++b)
            {
                type.blades[b] = b;
            }
            type.data = [](py::handle h) { return py::cast<Full &>(h).vector().data(); };
            type.create = [](const double *coefficients) { return py::cast(Full(Eigen::Map<const Eigen::Matrix<double, 32, 1>>(coefficients))); };
            registerAlgebraType(cls, &type);
            defineMultivectorInterface(cls, type);
            cls.def(py::init<>(), "The zero multivector.");
            cls.def(py::init([](py::object value) { return construct(value); }), py::arg("value"),
                    "From another multivector (a Point, a Motor, ...), from {blade: coefficient} (bitmasks or names), from a number (the "
                    "scalar part) or from the 32 coefficients in blade order.");
            cls.def_static(
              "blade",
              [](py::object blade, py::object value) {
                  Full f;
                  f.vector()(toBlade(blade, "blade")) = toScalar(value, "value");
                  return f;
              },
              py::arg("blade"), py::arg("value") = 1.0,
              "The multivector value * blade, e.g. Multivector.blade('ei'). blade: a bitmask (0 to 31) or a name; value: a number.");
        }

        /// The Euclidean parameters of a classification that its kind has, into `out`.
        void classificationParameters(const gafro::Classification<double> &c, py::dict &out)
        {
            using Kind = gafro::MultivectorKind;
            switch (c.kind)
            {
                case Kind::none:
                    out["reason"] = c.reason;
                    break;
                case Kind::point:
                    out["position"] = py::cast(numpyOrder(c.position));
                    break;
                case Kind::point_at_infinity:
                    break;
                case Kind::point_pair:
                    out["first"] = py::cast(numpyOrder(c.first));
                    out["second"] = py::cast(numpyOrder(c.second));
                    break;
                case Kind::line:
                    out["point"] = py::cast(numpyOrder(c.point));
                    out["direction"] = py::cast(numpyOrder(c.direction));
                    break;
                case Kind::dual_plane:
                case Kind::plane:
                    out["normal"] = py::cast(numpyOrder(c.normal));
                    out["distance"] = c.distance;
                    break;
                case Kind::circle:
                    out["normal"] = py::cast(numpyOrder(c.normal));
                    [[fallthrough]];
                case Kind::dual_sphere:
                case Kind::sphere:
                    out["center"] = py::cast(numpyOrder(c.center));
                    out["squared_radius"] = c.squared_radius;
                    out["radius"] = c.radius;
                    out["imaginary"] = c.imaginary();
                    break;
            }
        }

        /// classify: what a multivector is (gafro::classify), as a dict.
        void bindClassify(py::module_ &m)
        {
            m.def(
              "classify",
              [](py::object x) {
                  const gafro::Classification<double> c = gafro::classify(requireMultivector(x, "x"));
                  std::string kind = gafro::kindName(c.kind);
                  std::replace(kind.begin(), kind.end(), ' ', '_');  // the C++ enumerator: "point_pair", "dual_sphere", ...
                  py::dict out;
                  out["kind"] = kind;
                  out["grades"] = c.grades;
                  classificationParameters(c, out);
                  return out;
              },
              py::arg("x"),
              "What the multivector x is, as a dict: 'kind' ('point', 'point_at_infinity', 'dual_sphere', 'dual_plane', 'point_pair', "
              "'line', 'circle', 'plane', 'sphere' or 'none'), 'grades' (ascending) and the kind's parameters: position; first, second; "
              "point, direction (unit); normal (unit), distance (the plane normal . p = distance); center, squared_radius (negative when "
              "imaginary), radius, imaginary; for 'none', 'reason' in words. x: a multivector of any bound type (TypeError otherwise).");
        }

        /// The contractions, the scalar product, undual and meet of multivectors of any bound types.
        void bindAlgebraFunctions(py::module_ &m)
        {
            bindClassify(m);
            m.def(
              "leftContraction",
              [](py::object a, py::object b) { return combine(Operation::left_contraction, requireMultivector(a, "a"), requireMultivector(b, "b")); },
              py::arg("a"), py::arg("b"),
              "A _| B: for blades of grades r <= s the grade s - r part of A B. a, b: multivectors of any bound type (TypeError "
              "otherwise); returns a Multivector.");
            m.def(
              "rightContraction",
              [](py::object a, py::object b) {
                  return combine(Operation::right_contraction, requireMultivector(a, "a"), requireMultivector(b, "b"));
              },
              py::arg("a"), py::arg("b"),
              "A |_ B: for blades of grades r >= s the grade r - s part of A B. a, b: multivectors of any bound type (TypeError "
              "otherwise); returns a Multivector.");
            m.def(
              "scalarProduct",
              [](py::object a, py::object b) {
                  return Full(gafro::scalarProduct(requireMultivector(a, "a"), requireMultivector(b, "b"))).vector()(0);
              },
              py::arg("a"), py::arg("b"), "<A B>_0, as a number. a, b: multivectors of any bound type (TypeError otherwise).");
            m.def(
              "undual", [](py::object x) { return Full(gafro::undual(requireMultivector(x, "x"))); }, py::arg("x"),
              "X I, the inverse of dual(). x: a multivector of any bound type (TypeError otherwise); returns a Multivector.");
            m.def(
              "meet", [](py::object a, py::object b) { return Full(gafro::meet(requireMultivector(a, "a"), requireMultivector(b, "b"))); },
              py::arg("a"), py::arg("b"),
              "The meet (intersection) of two blades in their outer representation, (A* ^ B*) undualised: of grade grade(A) + grade(B) "
              "- 5, zero or at infinity when they do not meet. a, b: multivectors of any bound type; returns a Multivector.");
        }
    }  // namespace

    void bindAlgebra(py::module_ &m)
    {
        bindBlades(m);
        bindMultivectorClass(m);
        bindAlgebraFunctions(m);
    }

}  // namespace gafro_python
