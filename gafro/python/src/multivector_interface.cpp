// The interface every algebra class shares, compiled once for all of them: the registry that finds the bound algebra
// type of a Python value, the methods and operators of every class (defineMultivectorInterface) and apply for the
// versors without a C++ apply of their own. Each class only adds its own constructors and accessors
// (multivector_class.hpp).
#include "common.hpp"

#include <cmath>
#include <unordered_map>

namespace gafro_python
{
    std::string bladesOutside(const Full &f, gafro::BladeMask mask)
    {
        const double tolerance = gafro::Tolerance<double>::roundoff() * f.maxAbsCoefficient();
        std::string list;
        for (int b = 0; b < gafro::blades::count; ++b)
        {
            if (!((mask >> b) & 1u) && !(std::abs(f.vector()(b)) <= tolerance))
            {
                list += (list.empty() ? "" : ", ") + gafro::bladeName(b);
            }
        }
        return list;
    }

    namespace
    {
        std::unordered_map<PyTypeObject *, const AlgebraType *> &algebraTypes()
        {
            static std::unordered_map<PyTypeObject *, const AlgebraType *> types;
            return types;
        }
    }  // namespace

    void registerAlgebraType(py::handle cls, const AlgebraType *type)
    {
        algebraTypes()[reinterpret_cast<PyTypeObject *>(cls.ptr())] = type;
    }

    const AlgebraType *algebraType(py::handle value)
    {
        const auto &types = algebraTypes();
        if (const auto found = types.find(Py_TYPE(value.ptr())); found != types.end())
        {
            return found->second;
        }
        // Python subclasses of the bound types.
        for (const auto &[cls, type] : types)
        {
            if (PyObject_TypeCheck(value.ptr(), cls))
            {
                return type;
            }
        }
        return nullptr;
    }

    std::optional<Full> asFull(py::handle value)
    {
        const AlgebraType *type = algebraType(value);
        if (!type)
        {
            return std::nullopt;
        }
        const double *data = type->data(value);
        Full f;
        for (int k = 0; k < type->size; ++k)
        {
            f.vector()(type->blades[k]) = data[k];
        }
        return f;
    }

    namespace
    {
        template <class F, class... Extra>
        void method(py::handle cls, const char *name, F f, const Extra &...extra)
        {
            py::setattr(
              cls, name,
              py::cpp_function(std::move(f), py::name(name), py::is_method(cls), py::sibling(py::getattr(cls, name, py::none())), extra...));
        }

        template <class F, class... Extra>
        void staticMethod(py::handle cls, const char *name, F f, const Extra &...extra)
        {
            py::setattr(cls, name,
                        py::staticmethod(
                          py::cpp_function(std::move(f), py::name(name), py::scope(cls), py::sibling(py::getattr(cls, name, py::none())), extra...)));
        }

        py::object notImplemented()
        {
            return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        }

        Full toFullOf(const AlgebraType &type, py::handle self)
        {
            const double *data = type.data(self);
            Full f;
            for (int k = 0; k < type.size; ++k)
            {
                f.vector()(type.blades[k]) = data[k];
            }
            return f;
        }

        /// The blades of `type` from a general multivector; the others are dropped.
        py::object restricted(const AlgebraType &type, const Full &f)
        {
            double coefficients[32];
            for (int k = 0; k < type.size; ++k)
            {
                coefficients[k] = f.vector()(type.blades[k]);
            }
            return type.create(coefficients);
        }

        int storageIndex(const AlgebraType &type, py::handle blade)
        {
            const int b = toBlade(blade, "blade");
            for (int k = 0; k < type.size; ++k)
            {
                if (type.blades[k] == b)
                {
                    return k;
                }
            }
            std::string list;
            for (int k = 0; k < type.size; ++k)
            {
                list += (list.empty() ? "" : ", ") + gafro::bladeName(type.blades[k]);
            }
            throw py::value_error(type.name + " has no blade " + gafro::bladeName(b) + "; its blades are " + list);
        }

        std::string textOf(const AlgebraType &type, py::handle self)
        {
            return coefficientText(type.data(self), type);
        }

        Full scalarMultivector(double value)
        {
            Full f;
            f.vector()(0) = value;
            return f;
        }

        /// The coefficients: bladeList, fromVector, the numpy view vector(), get and set by blade, indexing, len.
        void defineCoefficients(py::handle cls, const AlgebraType *t)
        {
            staticMethod(
              cls, "bladeList", [t] { return std::vector<int>(t->blades.begin(), t->blades.begin() + t->size); },
              py::doc("The stored blades (bitmasks: e0 = 1, e1 = 2, e2 = 4, e3 = 8, ei = 16), in storage order."));
            staticMethod(
              cls, "fromVector",
              [t](py::object coefficients) {
                  const auto array = toArray(coefficients, "coefficients");
                  requireShape(array, { t->size }, "coefficients");
                  return t->create(array.data());
              },
              py::arg("coefficients"),
              py::doc("From the coefficients of the stored blades, in the order of bladeList().\n\n"
                      "coefficients: numbers, shape (size,) (size = len(bladeList()))."));
            method(
              cls, "vector",
              [t](py::object self) {
                  // A view of the coefficients: writing to it changes the object, as C++'s vector() reference does.
                  return py::array_t<double>({ static_cast<py::ssize_t>(t->size) }, { static_cast<py::ssize_t>(sizeof(double)) }, t->data(self),
                                             self);
              },
              py::doc("The coefficients in the order of bladeList(), as a numpy view of this object's storage: shape (size,); writing to "
                      "it changes the object."));
            method(
              cls, "get", [t](py::object self, py::object blade) { return t->data(self)[storageIndex(*t, blade)]; }, py::arg("blade"),
              py::doc("The coefficient of a blade, by bitmask (gafro.blades.e12) or name ('e12'); ValueError for a blade this type does not "
                      "store."));
            method(
              cls, "set",
              [t](py::object self, py::object blade, py::object value) { t->data(self)[storageIndex(*t, blade)] = toScalar(value, "value"); },
              py::arg("blade"), py::arg("value"),
              py::doc("Sets the coefficient of a blade. blade: bitmask (gafro.blades.e12) or name ('e12') of a stored blade; value: a "
                      "number."));
            method(
              cls, "__getitem__", [t](py::object self, py::object blade) { return t->data(self)[storageIndex(*t, blade)]; }, py::arg("blade"),
              py::doc("x[blade]: get(blade), the coefficient of a blade by bitmask or name."));
            method(
              cls, "__setitem__",
              [t](py::object self, py::object blade, py::object value) { t->data(self)[storageIndex(*t, blade)] = toScalar(value, "value"); },
              py::arg("blade"), py::arg("value"), py::doc("x[blade] = value: set(blade, value)."));
            method(
              cls, "__len__", [t](py::object) { return t->size; }, py::doc("The number of stored blades (size)."));
        }

        /// Reverse, inverse, dual, the grade parts, the norms and normalized.
        void defineNorms(py::handle cls, const AlgebraType *t)
        {
            method(
              cls, "reverse",
              [t](py::object self) {
                  double c[32];
                  const double *d = t->data(self);
                  for (int k = 0; k < t->size; ++k)
                  {
                      c[k] = gafro::detail::reverseSign(t->blades[k]) * d[k];
                  }
                  return t->create(c);
              },
              py::doc("~X: each blade of grade g times (-1)^(g(g-1)/2), as this type."));
            method(
              cls, "inverse",
              [t](py::object self) {
                  const Full x = toFullOf(*t, self);
                  const Full y = x.inverse();
                  const double largest = y.maxAbsCoefficient();
                  for (int b = 0; b < gafro::blades::count; ++b)
                  {
                      if (!((t->mask >> b) & 1u) && std::abs(y.vector()(b)) > gafro::Tolerance<double>::degenerate() * largest)
                      {
                          throw std::domain_error("Multivector::inverse: the inverse of " + textOf(*t, self) + " has the blade " +
                                                  gafro::bladeName(b) +
                                                  ", which this type does not store; convert to a type with all 32 blades first");
                      }
                  }
                  return restricted(*t, y);
              },
              py::doc("X^-1 with X X^-1 = 1, as this type; ValueError when X is not invertible or its inverse has blades this type does not store."));
            method(
              cls, "dual", [t](py::object self) { return dualOf(toFullOf(*t, self)); }, py::doc("X I^-1 with I = e0123i, as a Multivector."));
            method(
              cls, "grade", [t](py::object self, int g) { return gradePart(toFullOf(*t, self), g); }, py::arg("g"),
              py::doc("The part of grade g (0 to 5), as a Multivector; ValueError for another g."));
            method(
              cls, "squaredNorm", [t](py::object self) { return toFullOf(*t, self).squaredNorm(); },
              py::doc("<X ~X>_0 (it can be negative or zero in CGA)."));
            method(
              cls, "norm", [t](py::object self) { return toFullOf(*t, self).norm(); }, py::doc("sqrt(|<X ~X>_0|)."));
            method(
              cls, "normalized",
              [t](py::object self) {
                  const Full x = toFullOf(*t, self);
                  const double n = x.norm();
                  if (!(n > gafro::Tolerance<double>::degenerate() * x.maxAbsCoefficient()))
                  {
                      throw std::domain_error("Multivector::normalized: |<X ~X>_0| is zero for " + textOf(*t, self) +
                                              " (null multivectors such as points have no such norm)");
                  }
                  double c[32];
                  const double *d = t->data(self);
                  for (int k = 0; k < t->size; ++k)
                  {
                      c[k] = d[k] / n;
                  }
                  return t->create(c);
              },
              py::doc("X / norm(), as this type; ValueError when the norm is zero (points)."));
            method(
              cls, "maxAbsCoefficient", [t](py::object self) { return toFullOf(*t, self).maxAbsCoefficient(); },
              py::doc("The largest absolute coefficient, as a number."));
        }

        /// Negation, scaling by numbers (the type kept) and the geometric product with any multivector.
        void defineScaling(py::handle cls, const AlgebraType *t)
        {
            // Linear operations keep the type.
            const auto scaled = [](const AlgebraType &type, py::handle self, double factor) {
                double c[32];
                const double *d = type.data(self);
                for (int k = 0; k < type.size; ++k)
                {
                    c[k] = d[k] * factor;
                }
                return type.create(c);
            };
            method(
              cls, "__neg__", [t, scaled](py::object self) { return scaled(*t, self, -1.0); }, py::is_operator(),
              py::doc("-X: every coefficient negated, as this type."));
            method(
              cls, "__pos__", [t, scaled](py::object self) { return scaled(*t, self, 1.0); }, py::is_operator(),
              py::doc("+X: a copy, as this type."));
            method(
              cls, "__truediv__",
              [t, scaled](py::object self, py::object other) -> py::object {
                  if (const auto s = asScalar(other))
                  {
                      return scaled(*t, self, 1.0 / *s);
                  }
                  return notImplemented();
              },
              py::arg("other"), py::is_operator(),
              py::doc("X / other for a number other (int, float, numpy scalar; not bool): every coefficient divided, as this type. Other "
                      "values: NotImplemented."));
            method(
              cls, "__mul__",
              [t, scaled](py::object self, py::object other) -> py::object {
                  if (const auto s = asScalar(other))
                  {
                      return scaled(*t, self, *s);
                  }
                  if (const auto f = asFull(other))
                  {
                      return py::cast(combine(Operation::geometric, toFullOf(*t, self), *f));
                  }
                  return notImplemented();
              },
              py::arg("other"), py::is_operator(),
              py::doc("X * other. other: a number (int, float, numpy scalar; not bool): X scaled, as this type; or any multivector "
                      "(Multivector, Point, Motor, ...): the geometric product, as a Multivector. Other values: NotImplemented."));
            method(
              cls, "__rmul__",
              [t, scaled](py::object self, py::object other) -> py::object {
                  if (const auto s = asScalar(other))
                  {
                      return scaled(*t, self, *s);
                  }
                  if (const auto f = asFull(other))
                  {
                      return py::cast(combine(Operation::geometric, *f, toFullOf(*t, self)));
                  }
                  return notImplemented();
              },
              py::arg("other"), py::is_operator(),
              py::doc("other * X. other: a number: X scaled, as this type; or any multivector: the geometric product other X, as a "
                      "Multivector. Other values: NotImplemented."));
        }

        /// The outer and inner products, sums and differences.
        void defineSumsAndProducts(py::handle cls, const AlgebraType *t)
        {
            for (const auto &[name, operation] : { std::pair{ "__xor__", Operation::outer }, std::pair{ "__or__", Operation::inner } })
            {
                const Operation op = operation;
                const char *doc = op == Operation::outer
                                    ? "X ^ other: the outer (wedge) product. other: any multivector (Multivector, Point, Motor, ...) or a number "
                                      "(as a scalar multivector). Returns a Multivector; other values: NotImplemented."
                                    : "X | other: the inner product, for blades of grades r and s the grade |r - s| part of their geometric product "
                                      "(the \"fat dot\" product). other: any multivector or a number (as a scalar multivector). Returns a "
                                      "Multivector; other values: NotImplemented.";
                method(
                  cls, name,
                  [t, op](py::object self, py::object other) -> py::object {
                      if (const auto f = asFull(other))
                      {
                          return py::cast(combine(op, toFullOf(*t, self), *f));
                      }
                      if (const auto s = asScalar(other))
                      {
                          return py::cast(combine(op, toFullOf(*t, self), scalarMultivector(*s)));
                      }
                      return notImplemented();
                  },
                  py::arg("other"), py::is_operator(), py::doc(doc));
            }
            for (const auto &[name, operation] : { std::pair{ "__add__", Operation::sum }, std::pair{ "__sub__", Operation::difference } })
            {
                const Operation op = operation;
                const char *doc = op == Operation::sum
                                    ? "X + other, coefficient by coefficient. other: the same type (the result has this type) or another multivector "
                                      "(Multivector, Point, Motor, ...: the result is a Multivector). Numbers and other values: NotImplemented."
                                    : "X - other, coefficient by coefficient. other: the same type (the result has this type) or another multivector "
                                      "(the result is a Multivector). Numbers and other values: NotImplemented.";
                method(
                  cls, name,
                  [t, op](py::object self, py::object other) -> py::object {
                      if (algebraType(other) == t)
                      {
                          double c[32];
                          const double *a = t->data(self), *b = t->data(other);
                          for (int k = 0; k < t->size; ++k)
                          {
                              c[k] = op == Operation::sum ? a[k] + b[k] : a[k] - b[k];
                          }
                          return t->create(c);
                      }
                      if (const auto f = asFull(other))
                      {
                          return py::cast(combine(op, toFullOf(*t, self), *f));
                      }
                      return notImplemented();
                  },
                  py::arg("other"), py::is_operator(), py::doc(doc));
            }
        }

        /// repr, str and pickling.
        void defineTexts(py::handle cls, const AlgebraType *t)
        {
            method(
              cls, "__repr__", [t](py::object self) { return t->representation ? t->representation(self) : t->name + "(" + textOf(*t, self) + ")"; },
              py::doc("The type and what it describes (Point(1, 2, 3)), or its coefficients."));
            method(
              cls, "__str__", [t](py::object self) { return textOf(*t, self); },
              py::doc("The coefficients as C++ prints them: 1 + 0.5 e12 - 2 e3i."));
            // Pickling and copying: gafro._reconstruct(class, coefficients), a Python function of the package (functions of
            // an extension module cannot be pickled by reference, and pybind11 reserves __setstate__ for constructors).
            method(
              cls, "__reduce__",
              [t](py::object self) {
                  const auto cls = py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject *>(Py_TYPE(self.ptr())));
                  return py::make_tuple(py::module_::import("gafro").attr("_reconstruct"),
                                        py::make_tuple(cls, py::array_t<double>(t->size, t->data(self))));
              },
              py::doc("Pickling and copying: (gafro._reconstruct, (class, coefficients))."));
        }
    }  // namespace

    void defineMultivectorInterface(py::handle cls, const AlgebraType &type)
    {
        const AlgebraType *t = &type;
        // numpy defers to these classes' operators (array * motor is not an elementwise object product).
        py::setattr(cls, "__array_ufunc__", py::none());
        py::setattr(cls, "size", py::int_(type.size));
        defineCoefficients(cls, t);
        defineNorms(cls, t);
        defineScaling(cls, t);
        defineSumsAndProducts(cls, t);
        defineTexts(cls, t);
    }

    void defineGenericApply(py::handle cls)
    {
        // V X ~V for any bound X, as the type of X (the blades of V X ~V outside X's are dropped, as C++'s apply does).
        method(
          cls, "apply",
          [](py::object self, py::object value) -> py::object {
              const AlgebraType *x = algebraType(value);
              if (!x)
              {
                  throw py::type_error("apply: expected a multivector (Point, Line, Motor, ...), got " + describe(value));
              }
              const AlgebraType *v = algebraType(self);
              const Full versor = toFullOf(*v, self);
              Full reversed = versor;
              for (int b = 0; b < gafro::blades::count; ++b)
              {
                  reversed.vector()(b) *= gafro::detail::reverseSign(b);
              }
              return restricted(*x, combine(Operation::geometric, combine(Operation::geometric, versor, toFullOf(*x, value)), reversed));
          },
          py::arg("object"),
          py::doc("V X ~V, as the type of X (the blades outside X's type are dropped). object: any multivector (Point, Line, Motor, "
                  "Multivector, ...; TypeError otherwise)."));
    }

}  // namespace gafro_python
