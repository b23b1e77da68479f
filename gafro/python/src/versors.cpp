// The versors (rotors, translators, motors, dilators) with their generators, their closed products and their
// action on every bound type; twists, wrenches and the screw layout.
#include "multivector_class.hpp"

#include <gafro/physics/Twist.hxx>

namespace gafro_python
{
    namespace
    {
        using Rotor = gafro::Rotor<double>;
        using Translator = gafro::Translator<double>;
        using Motor = gafro::Motor<double>;
        using Dilator = gafro::Dilator<double>;
        using Twist = gafro::Twist<double>;
        using Wrench = gafro::Wrench<double>;
        using Screw = gafro::ScrewLayout<double>;

        /// "rotation angle 0.5 about (0, 0, 1)" for a unit rotor, "no rotation" for the identity.
        std::string rotationText(const Rotor &r)
        {
            const double angle = r.angle();
            if (angle <= 1e-15)
            {
                return "no rotation";
            }
            const Eigen::Vector3d w = Screw::angular(r.log().vector().head<3>());
            return "rotation angle " + number(angle) + " about " + tuple(w.normalized());
        }

        bool isUnit(double squared_norm)
        {
            return std::abs(squared_norm - 1.0) <= 1e-9;
        }

        std::string rotorRepresentation(const Rotor &r)
        {
            return isUnit(r.squaredNorm()) ? "Rotor(" + rotationText(r) + ")" : defaultRepresentation(r, "Rotor");
        }

        std::string translatorRepresentation(const Translator &t)
        {
            return t.get<gafro::blades::scalar>() == 1.0 ? "Translator(translation " + tuple(t.getTranslation()) + ")"
                                                         : defaultRepresentation(t, "Translator");
        }

        std::string motorRepresentation(const Motor &m)
        {
            try
            {
                const Motor unit = m.projected();
                if ((unit.vector() - m.vector()).cwiseAbs().maxCoeff() <= 1e-9)
                {
                    return "Motor(" + rotationText(m.getRotor()) + ", translation " + tuple(m.getTranslation()) + ")";
                }
            }
            catch (const std::domain_error &)
            {
            }
            return defaultRepresentation(m, "Motor");
        }

        std::string dilatorRepresentation(const Dilator &d)
        {
            return isUnit(d.squaredNorm()) && d.get<gafro::blades::scalar>() > 0 ? "Dilator(scale " + number(d.getScale()) + ")"
                                                                                  : defaultRepresentation(d, "Dilator");
        }

        /// A generator argument: the generator type itself, or its coefficients as an array.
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

        /// apply(X) = V X ~V as X's type: the C++ apply for the listed types (Motor's closed form for points), tried before
        /// the general one.
        template <class V, class... X>
        void defineApply(py::class_<V> &cls)
        {
            defineGenericApply(cls);
            (cls.def(
               "apply", [](const V &v, const X &x) { return v.apply(x); }, py::arg("object"), "V X ~V, as the type of X.", py::prepend()),
             ...);
        }

        /// The closed products A * B of the versor groups, before the general product in the overload order.
        template <class A, class... B>
        void defineClosedProducts(py::class_<A> &cls)
        {
            (cls.def(
               "__mul__", [](const A &a, const B &b) { return a * b; }, py::is_operator(), py::prepend()),
             ...);
        }

        py::array_t<double> screwColumns(py::handle value, const char *argument, py::ssize_t &columns)
        {
            auto array = toArray(value, argument);
            if (array.ndim() == 1)
            {
                requireShape(array, { 6 }, argument);
                columns = 0;
            }
            else
            {
                requireShape(array, { 6, -1 }, argument);
                columns = array.shape(1);
            }
            return array;
        }
    }  // namespace

    void bindVersors(py::module_ &m)
    {
        // Rotor
        auto rotor = defineMultivectorClass<Rotor>(m, "Rotor", "R = cos(angle / 2) - sin(angle / 2) B: a rotation about an axis through the origin.",
                                                   &rotorRepresentation);
        auto rotor_generator = defineMultivectorClass<Rotor::Generator>(rotor, "Generator", "The bivector b12 e12 + b13 e13 + b23 e23 of a rotation.",
                                                                       [](const Rotor::Generator &g) { return defaultRepresentation(g, "Rotor.Generator"); });
        rotor_generator.def(py::init<>());
        rotor_generator.def(py::init([](py::handle e12, py::handle e13, py::handle e23) {
                                return Rotor::Generator(toScalar(e12, "e12"), toScalar(e13, "e13"), toScalar(e23, "e23"));
                            }),
                            py::arg("e12"), py::arg("e13"), py::arg("e23"));
        rotor_generator.def(py::init([](py::handle value) { return toGenerator<Rotor::Generator>(value, "generator"); }), py::arg("coefficients"));

        rotor.def(py::init<>(), "The identity.");
        rotor.def(py::init([](py::handle generator, py::handle angle) {
                      return Rotor(toGenerator<Rotor::Generator>(generator, "generator"), toScalar(angle, "angle"));
                  }),
                  py::arg("generator"), py::arg("angle"),
                  "cos(angle / 2) - sin(angle / 2) B / |B| for the generator B = (e12, e13, e23): (1, 0, 0) turns about +z.");
        rotor.def(py::init([](py::handle value) {
                      return constructFrom<Rotor>(value, "Rotor", [](py::handle v) -> Rotor {
                          throw py::type_error("Rotor: expected a multivector with the blades of a rotor, got " + describe(v));
                      });
                  }),
                  py::arg("multivector"));
        rotor.def_static(
          "fromAxisAngle", [](py::handle axis, py::handle angle) { return Rotor::fromAxisAngle(toEigen<3>(axis, "axis"), toScalar(angle, "angle")); },
          py::arg("axis"), py::arg("angle"), "Rotation by angle about the axis (right hand), the axis normalised first.");
        rotor.def_static(
          "fromQuaternion",
          [](py::handle wxyz) {
              const Eigen::Vector4d q = toEigen<4>(wxyz, "quaternion");
              return Rotor(Eigen::Quaterniond(q(0), q(1), q(2), q(3)));
          },
          py::arg("quaternion"), "From the unit quaternion (w, x, y, z).");
        rotor.def_static(
          "exp", [](py::handle generator) { return Rotor::exp(toGenerator<Rotor::Generator>(generator, "generator")); }, py::arg("generator"),
          "exp(-B / 2).");
        rotor.def("log", &Rotor::log, "The generator B with exp(B) = +-R, angle |B| in [0, pi].");
        rotor.def("angle", &Rotor::angle, "The rotation angle in [0, pi].");
        rotor.def(
          "quaternion",
          [](const Rotor &r) {
              const Eigen::Quaterniond q = r.quaternion();
              return toNumpy(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
          },
          "The quaternion (w, x, y, z).");
        rotor.def(
          "toRotationMatrix", [](const Rotor &r) { return toNumpy(r.toRotationMatrix()); }, "The 3x3 rotation matrix.");

        // Translator
        auto translator = defineMultivectorClass<Translator>(m, "Translator", "T = 1 - 0.5 t ei: the translation by +t.", &translatorRepresentation);
        auto translator_generator = defineMultivectorClass<Translator::Generator>(
          translator, "Generator", "The translation t as x e1i + y e2i + z e3i.",
          [](const Translator::Generator &g) { return defaultRepresentation(g, "Translator.Generator"); });
        translator_generator.def(py::init<>());
        translator_generator.def(
          py::init([](py::handle x, py::handle y, py::handle z) { return Translator::Generator(toScalar(x, "x"), toScalar(y, "y"), toScalar(z, "z")); }),
          py::arg("x"), py::arg("y"), py::arg("z"));
        translator_generator.def(py::init([](py::handle value) { return toGenerator<Translator::Generator>(value, "translation"); }),
                                 py::arg("translation"));

        translator.def(py::init<>(), "The identity.");
        translator.def(py::init<const Translator::Generator &>(), py::arg("translation"));
        translator.def(py::init([](py::handle value) {
                           return constructFrom<Translator>(value, "Translator",
                                                            [](py::handle v) { return Translator(toEigen<3>(v, "translation")); });
                       }),
                       py::arg("translation"), "The translation by a 3-vector t (or from a multivector with a translator's blades).");
        translator.def_static(
          "exp", [](py::handle generator) { return Translator::exp(toGenerator<Translator::Generator>(generator, "generator")); }, py::arg("generator"));
        translator.def("log", &Translator::log, "The translation as a generator.");
        translator.def(
          "getTranslation", [](const Translator &t) { return toNumpy(t.getTranslation()); }, "The translation t.");

        // Motor
        auto motor = defineMultivectorClass<Motor>(m, "Motor", "M = T R: the rotation R followed by the translation T (a rigid motion).",
                                                   &motorRepresentation);
        auto motor_generator = defineMultivectorClass<Motor::Generator>(
          motor, "Generator", "The screw (e12, e13, e23, e1i, e2i, e3i): angular part (g23, -g13, g12), linear part (g1i, g2i, g3i).",
          [](const Motor::Generator &g) { return defaultRepresentation(g, "Motor.Generator"); });
        motor_generator.def(py::init<>());
        motor_generator.def(py::init([](py::handle e12, py::handle e13, py::handle e23, py::handle e1i, py::handle e2i, py::handle e3i) {
                                return Motor::Generator(toScalar(e12, "e12"), toScalar(e13, "e13"), toScalar(e23, "e23"), toScalar(e1i, "e1i"),
                                                        toScalar(e2i, "e2i"), toScalar(e3i, "e3i"));
                            }),
                            py::arg("e12"), py::arg("e13"), py::arg("e23"), py::arg("e1i"), py::arg("e2i"), py::arg("e3i"));
        motor_generator.def(py::init([](py::handle value) { return toGenerator<Motor::Generator>(value, "coefficients"); }), py::arg("coefficients"));

        motor.def(py::init<>(), "The identity.");
        motor.def(py::init<const Translator &, const Rotor &>(), py::arg("translator"), py::arg("rotor"), "T R: rotate, then translate.");
        motor.def(py::init<const Rotor &>(), py::arg("rotor"));
        motor.def(py::init<const Translator &>(), py::arg("translator"));
        motor.def(py::init([](py::handle value) {
                      return constructFrom<Motor>(value, "Motor", [](py::handle v) { return Motor(toEigen<4, 4>(v, "matrix")); });
                  }),
                  py::arg("matrix"),
                  "From a homogeneous 4x4 matrix (ValueError when it is not a rigid transformation), or from a multivector with a "
                  "motor's blades.");
        motor.def("getRotor", &Motor::getRotor);
        motor.def("getTranslator", &Motor::getTranslator);
        motor.def(
          "getTranslation", [](const Motor &mo) { return toNumpy(mo.getTranslation()); }, "The translation, a 3-vector.");
        motor.def(
          "toTransformationMatrix", [](const Motor &mo) { return toNumpy(mo.toTransformationMatrix()); }, "The homogeneous 4x4 matrix.");
        motor.def_static(
          "exp", [](py::handle generator) { return Motor::exp(toGenerator<Motor::Generator>(generator, "generator")); }, py::arg("generator"),
          "The screw-motion exponential of a generator (Motor.Generator or 6 coefficients).");
        motor.def("log", &Motor::log, "The generator g with exp(g) = M (rotation angle in [0, pi]); ValueError when M is no motion.");
        motor.def_static(
          "expJacobian", [](py::handle generator) { return toNumpy(Motor::expJacobian(toGenerator<Motor::Generator>(generator, "generator"))); },
          py::arg("generator"), "The right Jacobian of exp (6x6).");
        motor.def(
          "logJacobian", [](const Motor &mo) { return toNumpy(mo.logJacobian()); }, "The Jacobian of log under right perturbation (6x6).");
        // Motor.logJacobian(generator), C++'s static overload, called on the class.
        motor.def(
          "logJacobian", [](const Motor::Generator &g) { return toNumpy(Motor::logJacobian(g)); },
          "Motor.logJacobian(generator): the same from a motor's log().");
        motor.def("projected", &Motor::projected, "The nearest unit motor; ValueError when the rotor part is zero.");
        defineApply<Rotor, gafro::Point<double>>(rotor);
        defineApply<Translator, gafro::Point<double>>(translator);
        defineApply<Motor, gafro::PointPair<double>, gafro::Line<double>, gafro::Circle<double>, gafro::Plane<double>, gafro::Sphere<double>,
                    gafro::Point<double>>(motor);

        // Dilator
        auto dilator = defineMultivectorClass<Dilator>(m, "Dilator", "D = exp(0.5 l e0i): the scaling by e^l about the origin.", &dilatorRepresentation);
        dilator.def(py::init<>(), "The identity.");
        dilator.def(py::init([](py::handle value) {
                        return constructFrom<Dilator>(value, "Dilator", [](py::handle v) { return Dilator(toScalar(v, "factor")); });
                    }),
                    py::arg("factor"), "The scaling by a factor > 0 (ValueError otherwise).");
        dilator.def_static(
          "exp", [](py::handle l) { return Dilator::exp(toScalar(l, "log_scale")); }, py::arg("log_scale"));
        dilator.def("log", &Dilator::log);
        dilator.def("getScale", &Dilator::getScale);
        defineGenericApply(dilator);

        // The groups: R R' is a rotor, T T' a translator, other rigid pairs motors; dilators compose to dilators. The last
        // one defined is tried first: motor * motor.
        defineClosedProducts<Dilator, Dilator>(dilator);
        defineClosedProducts<Rotor, Translator, Motor, Rotor>(rotor);
        defineClosedProducts<Translator, Rotor, Motor, Translator>(translator);
        defineClosedProducts<Motor, Translator, Rotor, Motor>(motor);

        // Twists and wrenches
        auto twist = defineMultivectorClass<Twist>(m, "Twist", "A spatial velocity in the screw layout: angular w, linear v of the point at the origin.");
        twist.def(py::init<>());
        twist.def(py::init([](py::handle angular, py::handle linear) { return Twist(toEigen<3>(angular, "angular"), toEigen<3>(linear, "linear")); }),
                  py::arg("angular"), py::arg("linear"));
        twist.def(py::init([](py::handle value) { return toGenerator<Twist>(value, "coefficients"); }), py::arg("coefficients"));
        twist.def_static(
          "fromEigen", [](py::handle wv) { return Twist::fromEigen(toEigen<6>(wv, "angular_linear")); }, py::arg("angular_linear"), "From (w, v).");
        twist.def(
          "angular", [](const Twist &t) { return toNumpy(t.angular()); });
        twist.def(
          "linear", [](const Twist &t) { return toNumpy(t.linear()); });
        twist.def(
          "toEigen", [](const Twist &t) { return toNumpy(t.toEigen()); }, "(w, v).");
        twist.def(
          "toLinearAngular", [](const Twist &t) { return toNumpy(t.toLinearAngular()); }, "(v, w), the order of KDL and geometry_msgs.");

        auto wrench = defineMultivectorClass<Wrench>(m, "Wrench", "A spatial force in the screw layout: torque n about the origin, force f.");
        wrench.def(py::init<>());
        wrench.def(py::init([](py::handle torque, py::handle force) { return Wrench(toEigen<3>(torque, "torque"), toEigen<3>(force, "force")); }),
                   py::arg("torque"), py::arg("force"));
        wrench.def(py::init([](py::handle value) { return toGenerator<Wrench>(value, "coefficients"); }), py::arg("coefficients"));
        wrench.def_static(
          "fromEigen", [](py::handle nf) { return Wrench::fromEigen(toEigen<6>(nf, "torque_force")); }, py::arg("torque_force"), "From (n, f).");
        wrench.def(
          "torque", [](const Wrench &w) { return toNumpy(w.torque()); });
        wrench.def(
          "force", [](const Wrench &w) { return toNumpy(w.force()); });
        wrench.def(
          "toEigen", [](const Wrench &w) { return toNumpy(w.toEigen()); }, "(n, f).");
        wrench.def(
          "toLinearAngular", [](const Wrench &w) { return toNumpy(w.toLinearAngular()); }, "(f, n).");
        wrench.def("expressedIn", &Wrench::expressedIn, py::arg("frame"), "The wrench in the frame whose pose is `frame`.");

        // The screw layout of generators, twists, wrenches and Jacobian columns.
        py::class_<Screw> screw(m, "ScrewLayout",
                                "The layout (e12, e13, e23, e1i, e2i, e3i) of screws: angular w as (wz, -wy, wx), then linear v.");
        screw.def_static(
          "dual", [](py::handle v) { return toNumpy(Screw::dual(toEigen<3>(v, "v"))); }, py::arg("v"), "(v2, -v1, v0).");
        screw.def_static(
          "coefficients",
          [](py::handle angular, py::handle linear) { return toNumpy(Screw::coefficients(toEigen<3>(angular, "angular"), toEigen<3>(linear, "linear"))); },
          py::arg("angular"), py::arg("linear"));
        screw.def_static(
          "angular",
          [](py::handle screws) {
              py::ssize_t n = 0;
              const auto a = screwColumns(screws, "screws", n);
              const double *g = a.data();
              if (n == 0)
              {
                  return toNumpy(Eigen::Vector3d(g[2], -g[1], g[0]));
              }
              py::array_t<double> out({ py::ssize_t(3), n });
              for (py::ssize_t j = 0; j < n; ++j)
              {
                  out.mutable_at(0, j) = g[2 * n + j];
                  out.mutable_at(1, j) = -g[1 * n + j];
                  out.mutable_at(2, j) = g[0 * n + j];
              }
              return out;
          },
          py::arg("screws"), "The angular part w of a screw (6,) or of each column of a (6, n) matrix.");
        screw.def_static(
          "linear",
          [](py::handle screws) {
              py::ssize_t n = 0;
              const auto a = screwColumns(screws, "screws", n);
              const double *g = a.data();
              if (n == 0)
              {
                  return toNumpy(Eigen::Vector3d(g[3], g[4], g[5]));
              }
              py::array_t<double> out({ py::ssize_t(3), n });
              for (py::ssize_t j = 0; j < n; ++j)
              {
                  for (int i = 0; i < 3; ++i)
                  {
                      out.mutable_at(i, j) = g[(3 + i) * n + j];
                  }
              }
              return out;
          },
          py::arg("screws"), "The linear part v of a screw (6,) or of each column of a (6, n) matrix.");
        screw.def_static(
          "toLinearAngular",
          [](py::handle screws) {
              py::ssize_t n = 0;
              const auto a = screwColumns(screws, "screws", n);
              const double *g = a.data();
              const py::ssize_t columns = n == 0 ? 1 : n;
              py::array_t<double> out = n == 0 ? py::array_t<double>(6) : py::array_t<double>({ py::ssize_t(6), n });
              double *o = out.mutable_data();
              for (py::ssize_t j = 0; j < columns; ++j)
              {
                  const auto at = [&](int row) { return g[row * columns + j]; };
                  const double values[6] = { at(3), at(4), at(5), at(2), -at(1), at(0) };
                  for (int i = 0; i < 6; ++i)
                  {
                      o[i * columns + j] = values[i];
                  }
              }
              return out;
          },
          py::arg("screws"), "Rows (v, w), the order of KDL and ROS, of a screw (6,) or a (6, n) matrix of screws.");
    }

}  // namespace gafro_python
