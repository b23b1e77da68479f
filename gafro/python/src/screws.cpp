// Twists and wrenches, bivectors in the layout of Motor.Generator, and that layout (ScrewLayout) for screws and the
// columns of Jacobians.
#include "bindings.hpp"
#include "multivector_class.hpp"

#include <gafro/physics/Twist.hxx>

namespace gafro_python
{
    namespace
    {
        using Twist = gafro::Twist<double>;
        using Wrench = gafro::Wrench<double>;
        using Screw = gafro::ScrewLayout<double>;

        /// One screw, shape (6,) (columns = 0), or n screws as the columns of a (6, n) array (columns = n).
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

        /// The angular parts (w as a 3-vector) of a screw, shape (3,), or of the columns of a (6, n) array, shape (3, n).
        py::array_t<double> angularParts(py::object screws)
        {
            py::ssize_t n = 0;
            const auto a = screwColumns(screws, "screws", n);
            const double *g = a.data();
            if (n == 0)
            {
                const double w[3] = { g[2], -g[1], g[0] };
                return py::array_t<double>(3, w);
            }
            py::array_t<double> out({ py::ssize_t(3), n });
            for (py::ssize_t j = 0; j < n; ++j)
            {
                out.mutable_at(0, j) = g[2 * n + j];
                out.mutable_at(1, j) = -g[1 * n + j];
                out.mutable_at(2, j) = g[0 * n + j];
            }
            return out;
        }

        /// The linear parts v of a screw, shape (3,), or of the columns of a (6, n) array, shape (3, n).
        py::array_t<double> linearParts(py::object screws)
        {
            py::ssize_t n = 0;
            const auto a = screwColumns(screws, "screws", n);
            const double *g = a.data();
            if (n == 0)
            {
                return py::array_t<double>(3, g + 3);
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
        }

        /// The rows (v, w) of a screw, shape (6,), or of the columns of a (6, n) array, shape (6, n).
        py::array_t<double> linearAngular(py::object screws)
        {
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
        }

        /// Twist: a spatial velocity.
        void bindTwist(py::module_ &m)
        {
            auto twist = defineMultivectorClass<Twist>(
              m, "Twist",
              "A spatial velocity as a bivector in the layout of Motor.Generator (ScrewLayout): angular "
              "velocity w (rad/s) and linear velocity v (m/s) of the point at the frame origin. Motor.exp of "
              "(dt times) a twist is the motion it generates.");
            twist.def(py::init<>(), "Zero.");
            twist.def(
              py::init([](py::object angular, py::object linear) { return Twist(toEigen<3>(angular, "angular"), toEigen<3>(linear, "linear")); }),
              py::arg("angular"), py::arg("linear"), "From the angular velocity w (shape (3,), rad/s) and the linear velocity v (shape (3,), m/s).");
            twist.def(py::init([](py::object value) { return toGenerator<Twist>(value, "coefficients"); }), py::arg("coefficients"),
                      "From the coefficients (e12, e13, e23, e1i, e2i, e3i), shape (6,), or from a multivector with these blades.");
            twist.def_static(
              "fromEigen", [](py::object wv) { return Twist::fromEigen(toEigen<6>(wv, "angular_linear")); }, py::arg("angular_linear"),
              "From (w, v), angular first, shape (6,).");
            twist.def(
              "angular", [](const Twist &t) { return numpyOrder(t.angular()); }, "The angular velocity w, shape (3,).");
            twist.def(
              "linear", [](const Twist &t) { return numpyOrder(t.linear()); }, "The linear velocity v of the point at the frame origin, shape (3,).");
            twist.def(
              "toEigen", [](const Twist &t) { return numpyOrder(t.toEigen()); }, "(w, v), angular first, shape (6,).");
            twist.def(
              "toLinearAngular", [](const Twist &t) { return numpyOrder(t.toLinearAngular()); },
              "(v, w), shape (6,): the order of KDL::Twist and geometry_msgs/Twist.");
        }

        /// Wrench: a spatial force.
        void bindWrench(py::module_ &m)
        {
            auto wrench = defineMultivectorClass<Wrench>(
              m, "Wrench",
              "A spatial force as a bivector in the layout of Twist (ScrewLayout): torque n (N m) about the "
              "frame origin and force f (N).");
            wrench.def(py::init<>(), "Zero.");
            wrench.def(py::init([](py::object torque, py::object force) { return Wrench(toEigen<3>(torque, "torque"), toEigen<3>(force, "force")); }),
                       py::arg("torque"), py::arg("force"),
                       "From the torque n (shape (3,), N m) about the frame origin and the force f (shape (3,), N).");
            wrench.def(py::init([](py::object value) { return toGenerator<Wrench>(value, "coefficients"); }), py::arg("coefficients"),
                       "From the coefficients (e12, e13, e23, e1i, e2i, e3i), shape (6,), or from a multivector with these blades.");
            wrench.def_static(
              "fromEigen", [](py::object nf) { return Wrench::fromEigen(toEigen<6>(nf, "torque_force")); }, py::arg("torque_force"),
              "From (n, f), torque first, shape (6,).");
            wrench.def(
              "torque", [](const Wrench &w) { return numpyOrder(w.torque()); }, "The torque n about the frame origin, shape (3,).");
            wrench.def(
              "force", [](const Wrench &w) { return numpyOrder(w.force()); }, "The force f, shape (3,).");
            wrench.def(
              "toEigen", [](const Wrench &w) { return numpyOrder(w.toEigen()); }, "(n, f), torque first, shape (6,).");
            wrench.def(
              "toLinearAngular", [](const Wrench &w) { return numpyOrder(w.toLinearAngular()); },
              "(f, n), shape (6,): the order of KDL::Wrench and geometry_msgs/Wrench.");
            wrench.def("expressedIn", &Wrench::expressedIn, py::arg("frame"),
                       "The same wrench expressed in the frame whose pose (a Motor, in the current frame) is `frame`: the torque is taken "
                       "about the new origin.");
        }

        /// ScrewLayout: the coefficients of screws and their angular and linear parts.
        void bindScrewLayout(py::module_ &m)
        {
            py::class_<Screw> screw(m, "ScrewLayout",
                                    "The layout (e12, e13, e23, e1i, e2i, e3i) of screws: angular w as (wz, -wy, wx), then linear v.");
            screw.def_static(
              "dual", [](py::object v) { return numpyOrder(Screw::dual(toEigen<3>(v, "v"))); }, py::arg("v"),
              "(e12, e13, e23) of a 3-vector, or the 3-vector of (e12, e13, e23): (v2, -v1, v0). v: shape (3,); returns shape (3,).");
            screw.def_static(
              "coefficients",
              [](py::object angular, py::object linear) {
                  return numpyOrder(Screw::coefficients(toEigen<3>(angular, "angular"), toEigen<3>(linear, "linear")));
              },
              py::arg("angular"), py::arg("linear"),
              "The six coefficients (e12, e13, e23, e1i, e2i, e3i), shape (6,), of the screw with angular part w and linear part v (each "
              "shape (3,)).");
            screw.def_static("angular", &angularParts, py::arg("screws"), "The angular part w of a screw (6,) or of each column of a (6, n) matrix.");
            screw.def_static("linear", &linearParts, py::arg("screws"), "The linear part v of a screw (6,) or of each column of a (6, n) matrix.");
            screw.def_static("toLinearAngular", &linearAngular, py::arg("screws"),
                             "Rows (v, w), the order of KDL and ROS, of a screw (6,) or a (6, n) matrix of screws.");
        }
    }  // namespace

    void bindScrews(py::module_ &m)
    {
        bindTwist(m);
        bindWrench(m);
        bindScrewLayout(m);
    }

}  // namespace gafro_python
