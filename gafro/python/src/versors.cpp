// The versors (rotors, translators, motors, dilators) with their generators, their closed products and their
// action on every bound type.
#include "bindings.hpp"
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
               "__mul__", [](const A &a, const B &b) { return a * b; }, py::arg("other"), py::is_operator(), py::prepend(),
               "The closed product of the versor groups: rotor * rotor is a Rotor, translator * translator a Translator, any other pair "
               "of rotors, translators and motors a Motor, dilator * dilator a Dilator; (A * B).apply(X) = A.apply(B.apply(X))."),
             ...);
        }

        /// Rotor and Rotor.Generator: rotations about axes through the origin.
        py::class_<Rotor> bindRotor(py::module_ &m)
        {
            auto rotor = defineMultivectorClass<Rotor>(
              m, "Rotor", "R = cos(angle / 2) - sin(angle / 2) B: a rotation about an axis through the origin.", &rotorRepresentation);
            auto rotor_generator = defineMultivectorClass<Rotor::Generator>(
              rotor, "Generator", "The bivector b12 e12 + b13 e13 + b23 e23 of a rotation.",
              [](const Rotor::Generator &g) { return defaultRepresentation(g, "Rotor.Generator"); });
            rotor_generator.def(py::init<>(), "Zero.");
            rotor_generator.def(py::init([](py::object e12, py::object e13, py::object e23) {
                                    return Rotor::Generator(toScalar(e12, "e12"), toScalar(e13, "e13"), toScalar(e23, "e23"));
                                }),
                                py::arg("e12"), py::arg("e13"), py::arg("e23"),
                                "b12 e12 + b13 e13 + b23 e23 from its three coefficients (numbers); the rotation about the unit axis n is "
                                "(n_z, -n_y, n_x) times the angle.");
            rotor_generator.def(py::init([](py::object value) { return toGenerator<Rotor::Generator>(value, "generator"); }), py::arg("coefficients"),
                                "From the coefficients (e12, e13, e23), shape (3,), or from a multivector with these blades.");

            rotor.def(py::init<>(), "The identity.");
            rotor.def(py::init([](py::object generator, py::object angle) {
                          return Rotor(toGenerator<Rotor::Generator>(generator, "generator"), toScalar(angle, "angle"));
                      }),
                      py::arg("generator"), py::arg("angle"),
                      "cos(angle / 2) - sin(angle / 2) B / |B| for the generator B = (e12, e13, e23) (a Rotor.Generator or shape (3,)) and "
                      "the angle in radians: (1, 0, 0) turns about +z; the identity when B = 0.");
            rotor.def(py::init([](py::object value) {
                          return constructFrom<Rotor>(value, "Rotor", [](py::handle v) -> Rotor {
                              throw py::type_error("Rotor: expected a multivector with the blades of a rotor, got " + describe(v));
                          });
                      }),
                      py::arg("multivector"), "From a multivector with the blades of a rotor (scalar, e12, e13, e23); TypeError for other values.");
            rotor.def_static(
              "fromAxisAngle",
              [](py::object axis, py::object angle) { return Rotor::fromAxisAngle(toEigen<3>(axis, "axis"), toScalar(angle, "angle")); },
              py::arg("axis"), py::arg("angle"), "Rotation by angle (radians) about the axis (shape (3,); right hand), the axis normalised first.");
            rotor.def_static(
              "fromQuaternion",
              [](py::object wxyz) {
                  const Eigen::Vector4d q = toEigen<4>(wxyz, "quaternion");
                  return Rotor(Eigen::Quaterniond(q(0), q(1), q(2), q(3)));
              },
              py::arg("quaternion"), "From the unit quaternion (w, x, y, z).");
            rotor.def_static(
              "exp", [](py::object generator) { return Rotor::exp(toGenerator<Rotor::Generator>(generator, "generator")); }, py::arg("generator"),
              "exp(-B / 2) = cos(|B| / 2) - sin(|B| / 2) B / |B|: the rotation by the angle |B| (radians). generator: a Rotor.Generator or "
              "its coefficients (e12, e13, e23), shape (3,).");
            rotor.def("log", &Rotor::log, "The generator B with exp(B) = +-R, angle |B| in [0, pi].");
            rotor.def("angle", &Rotor::angle, "The rotation angle in [0, pi] (radians).");
            rotor.def(
              "quaternion",
              [](const Rotor &r) {
                  const Eigen::Quaterniond q = r.quaternion();
                  return numpyOrder(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
              },
              "The quaternion (w, x, y, z).");
            rotor.def(
              "toRotationMatrix", [](const Rotor &r) { return numpyOrder(r.toRotationMatrix()); }, "The rotation matrix, shape (3, 3).");
            return rotor;
        }

        /// Translator and Translator.Generator: translations.
        py::class_<Translator> bindTranslator(py::module_ &m)
        {
            auto translator = defineMultivectorClass<Translator>(m, "Translator", "T = 1 - 0.5 t ei: the translation by +t.",
                                                                 &translatorRepresentation);
            auto translator_generator = defineMultivectorClass<Translator::Generator>(
              translator, "Generator", "The translation t as x e1i + y e2i + z e3i.",
              [](const Translator::Generator &g) { return defaultRepresentation(g, "Translator.Generator"); });
            translator_generator.def(py::init<>(), "Zero.");
            translator_generator.def(py::init([](py::object x, py::object y, py::object z) {
                                         return Translator::Generator(toScalar(x, "x"), toScalar(y, "y"), toScalar(z, "z"));
                                     }),
                                     py::arg("x"), py::arg("y"), py::arg("z"), "The translation (x, y, z) (numbers, metres).");
            translator_generator.def(py::init([](py::object value) { return toGenerator<Translator::Generator>(value, "translation"); }),
                                     py::arg("translation"), "From the translation, shape (3,) (metres), or from a multivector with these blades.");

            translator.def(py::init<>(), "The identity.");
            translator.def(py::init<const Translator::Generator &>(), py::arg("translation"),
                           "1 - 0.5 t ei for the translation t as a Translator.Generator.");
            translator.def(py::init([](py::object value) {
                               return constructFrom<Translator>(value, "Translator",
                                                                [](py::handle v) { return Translator(toEigen<3>(v, "translation")); });
                           }),
                           py::arg("translation"),
                           "The translation by t, shape (3,) (metres), or from a multivector with a translator's blades (scalar, e1i, e2i, e3i).");
            translator.def_static(
              "exp", [](py::object generator) { return Translator::exp(toGenerator<Translator::Generator>(generator, "generator")); },
              py::arg("generator"), "exp(-0.5 t ei) = 1 - 0.5 t ei. generator: a Translator.Generator or the translation t, shape (3,) (metres).");
            translator.def("log", &Translator::log, "The translation t, as a Translator.Generator.");
            translator.def(
              "getTranslation", [](const Translator &t) { return numpyOrder(t.getTranslation()); }, "The translation t, shape (3,) (metres).");
            return translator;
        }

        /// Motor and Motor.Generator: rigid motions, their exp and log and the Jacobians of both.
        py::class_<Motor> bindMotor(py::module_ &m)
        {
            auto motor = defineMultivectorClass<Motor>(m, "Motor",
                                                       "M = T R: the rotation R followed by the translation T (a rigid motion). Composition is the "
                                                       "geometric product: (M1 * M2).apply(X) = M1.apply(M2.apply(X)), like the product of their "
                                                       "matrices. exp and log are the screw-motion (SE(3)) maps of a Motor.Generator.",
                                                       &motorRepresentation);
            auto motor_generator = defineMultivectorClass<Motor::Generator>(
              motor, "Generator", "The screw (e12, e13, e23, e1i, e2i, e3i): angular part (g23, -g13, g12), linear part (g1i, g2i, g3i).",
              [](const Motor::Generator &g) { return defaultRepresentation(g, "Motor.Generator"); });
            motor_generator.def(py::init<>(), "Zero.");
            motor_generator.def(py::init([](py::object e12, py::object e13, py::object e23, py::object e1i, py::object e2i, py::object e3i) {
                                    return Motor::Generator(toScalar(e12, "e12"), toScalar(e13, "e13"), toScalar(e23, "e23"), toScalar(e1i, "e1i"),
                                                            toScalar(e2i, "e2i"), toScalar(e3i, "e3i"));
                                }),
                                py::arg("e12"), py::arg("e13"), py::arg("e23"), py::arg("e1i"), py::arg("e2i"), py::arg("e3i"),
                                "From the six coefficients (numbers): the angular part w = (e23, -e13, e12) (radians), the linear part v = "
                                "(e1i, e2i, e3i) (metres).");
            motor_generator.def(py::init([](py::object value) { return toGenerator<Motor::Generator>(value, "coefficients"); }),
                                py::arg("coefficients"),
                                "From the coefficients (e12, e13, e23, e1i, e2i, e3i), shape (6,), or from a multivector with these blades.");

            motor.def(py::init<>(), "The identity.");
            motor.def(py::init<const Translator &, const Rotor &>(), py::arg("translator"), py::arg("rotor"), "T R: rotate, then translate.");
            motor.def(py::init<const Rotor &>(), py::arg("rotor"), "The pure rotation R.");
            motor.def(py::init<const Translator &>(), py::arg("translator"), "The pure translation T.");
            motor.def(py::init([](py::object value) {
                          return constructFrom<Motor>(value, "Motor", [](py::handle v) { return Motor(toEigen<4, 4>(v, "matrix")); });
                      }),
                      py::arg("matrix"),
                      "From a homogeneous transformation matrix, shape (4, 4), translation in metres (ValueError when its rotation block is not "
                      "orthonormal with determinant 1 or its last row is not (0, 0, 0, 1)), or from a multivector with a motor's blades.");
            motor.def("getRotor", &Motor::getRotor, "The rotor R of M = T R.");
            motor.def("getTranslator", &Motor::getTranslator, "The translator T of M = T R.");
            motor.def(
              "getTranslation", [](const Motor &mo) { return numpyOrder(mo.getTranslation()); }, "The translation, shape (3,) (metres).");
            motor.def(
              "toTransformationMatrix", [](const Motor &mo) { return numpyOrder(mo.toTransformationMatrix()); },
              "The homogeneous transformation matrix, shape (4, 4).");
            motor.def_static(
              "exp", [](py::object generator) { return Motor::exp(toGenerator<Motor::Generator>(generator, "generator")); }, py::arg("generator"),
              "The screw-motion exponential exp_GA(-g / 2) of a generator g (a Motor.Generator or its 6 coefficients, shape (6,)): the "
              "motion of the twist with angular part (g23, -g13, g12) (radians) and linear part (g1i, g2i, g3i) (metres).");
            motor.def("log", &Motor::log, "The generator g with exp(g) = M (rotation angle in [0, pi]); ValueError when M is no motion.");
            motor.def_static(
              "expJacobian",
              [](py::object generator) { return numpyOrder(Motor::expJacobian(toGenerator<Motor::Generator>(generator, "generator"))); },
              py::arg("generator"),
              "The right Jacobian J of exp, shape (6, 6): exp(g + d) = exp(g) * exp(J d) to first order in d. generator: a Motor.Generator or "
              "shape (6,).");
            motor.def(
              "logJacobian", [](const Motor &mo) { return numpyOrder(mo.logJacobian()); },
              "The Jacobian J of log under right perturbation, shape (6, 6): log(M * exp(d)) = log(M) + J d to first order; the inverse of "
              "expJacobian(log()).");
            // Motor.logJacobian(generator), C++'s static overload, called on the class.
            motor.def(
              "logJacobian", [](const Motor::Generator &g) { return numpyOrder(Motor::logJacobian(g)); },
              "Motor.logJacobian(generator): the same from a motor's log() (a Motor.Generator), when the caller has it already; shape (6, 6).");
            motor.def("projected", &Motor::projected,
                      "The unit motor nearest to this one (M ~M = 1: the rotor part scaled to unit norm, the dual part projected); ValueError "
                      "when the rotor part is zero or not finite.");
            return motor;
        }

        /// Dilator: scalings about the origin.
        py::class_<Dilator> bindDilator(py::module_ &m)
        {
            auto dilator = defineMultivectorClass<Dilator>(
              m, "Dilator",
              "D = cosh(l / 2) + sinh(l / 2) e0i = exp(0.5 l e0i): the scaling of space by e^l about the "
              "origin.",
              &dilatorRepresentation);
            dilator.def(py::init<>(), "The identity.");
            dilator.def(py::init([](py::object value) {
                            return constructFrom<Dilator>(value, "Dilator", [](py::handle v) { return Dilator(toScalar(v, "factor")); });
                        }),
                        py::arg("factor"),
                        "The scaling by a factor > 0 (a number; ValueError otherwise), or from a multivector with a dilator's blades (scalar, "
                        "e0i).");
            dilator.def_static(
              "exp", [](py::object l) { return Dilator::exp(toScalar(l, "log_scale")); }, py::arg("log_scale"),
              "exp(0.5 l e0i) for the log-scale l (a number): the scaling by e^l.");
            dilator.def("log", &Dilator::log, "The log-scale l.");
            dilator.def("getScale", &Dilator::getScale, "The scale factor e^l.");
            defineGenericApply(dilator);
            return dilator;
        }
    }  // namespace

    void bindVersors(py::module_ &m)
    {
        auto rotor = bindRotor(m);
        auto translator = bindTranslator(m);
        auto motor = bindMotor(m);
        defineApply<Rotor, gafro::Point<double>>(rotor);
        defineApply<Translator, gafro::Point<double>>(translator);
        defineApply<Motor, gafro::PointPair<double>, gafro::Line<double>, gafro::Circle<double>, gafro::Plane<double>, gafro::Sphere<double>,
                    gafro::Point<double>>(motor);
        auto dilator = bindDilator(m);

        // The groups: R R' is a rotor, T T' a translator, other rigid pairs motors; dilators compose to dilators. The last
        // one defined is tried first: motor * motor.
        defineClosedProducts<Dilator, Dilator>(dilator);
        defineClosedProducts<Rotor, Translator, Motor, Rotor>(rotor);
        defineClosedProducts<Translator, Rotor, Motor, Translator>(translator);
        defineClosedProducts<Motor, Translator, Rotor, Motor>(motor);
    }

}  // namespace gafro_python
