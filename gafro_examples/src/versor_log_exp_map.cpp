// Tutorial 4: versors as exponentials of bivectors, and their logarithms.
//
// The rigid body motions of CGA are even versors, and each of them is the exponential of a bivector,
// its generator:
//   - a rotor        R = exp(-B / 2) = cos(theta / 2) - sin(theta / 2) B / theta,
//     for a Euclidean bivector B = b12 e12 + b13 e13 + b23 e23 of norm theta (the rotation angle);
//     B = n_z e12 - n_y e13 + n_x e23 generates the rotation about the unit axis n;
//   - a translator   T = exp(-t ei / 2) = 1 - 0.5 t ei, for the translation t = x e1i + y e2i + z e3i
//     (the series stops after the linear term because ei^2 = 0);
//   - a motor        M = exp(-(B + t ei) / 2), the screw motion of the twist with angular part B and
//     linear part t. gafro's Motor::Generator holds (e12, e13, e23, e1i, e2i, e3i).
// The logarithm inverts the exponential. It is what makes versors usable for interpolation, averaging
// and optimisation: exp(s log M) moves along the screw of M, and exp(0.5 log M) is its "square root".
//
// Each exponential is compared with the rotation matrix or the matrix exponential of the twist
// computed by Eigen.

#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

using namespace gafro;
using examples::ErrorLog;
using examples::maxAbsDiff;

namespace
{


    /// The 4x4 twist matrix [[w]x, v; 0, 0] of se(3) that corresponds to a motor generator: angular part
    /// w = (g23, -g13, g12), linear part v = (g1i, g2i, g3i).
    Eigen::Matrix4d twistMatrix(const Motor<double>::Generator &g)
    {
        const auto &p = g.vector();
        const Eigen::Vector3d w(p(2), -p(1), p(0));
        Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
        m.topLeftCorner<3, 3>() << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
        m.topRightCorner<3, 1>() = p.tail<3>();
        return m;
    }

    /// The rotor of Eigen's angle-axis rotation, cos(theta / 2) - sin(theta / 2) (n_z e12 - n_y e13 + n_x e23),
    /// as the coefficients (scalar, e12, e13, e23).
    Eigen::Vector4d rotorClosedForm(const Eigen::Vector3d &axis, double angle)
    {
        const double c = std::cos(0.5 * angle), s = std::sin(0.5 * angle);
        return Eigen::Vector4d(c, -s * axis.z(), s * axis.y(), -s * axis.x());
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        std::cout << "=== Rotor = exp(generator) ===\n";
        // The rotation by theta about the unit axis n.
        const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
        const double theta = 1.2;
        const Rotor<double>::Generator B(theta * n.z(), -theta * n.y(), theta * n.x());
        const Rotor<double> R = Rotor<double>::exp(B);
        std::cout << "generator B: " << B << "\n";
        std::cout << "R = exp(B): " << R << "\n";
        log.add("exp(B) against cos(theta/2) - sin(theta/2) B/theta", maxAbsDiff(R.vector(), rotorClosedForm(n, theta)));
        log.add("exp(B) rotation matrix against Eigen::AngleAxisd",
                maxAbsDiff(R.toRotationMatrix(), Eigen::AngleAxisd(theta, n).toRotationMatrix()));
        log.add("R ~R = 1", std::abs((R * R.reverse()).evaluate().get<blades::scalar>() - 1.0));
        // The same rotor from the other constructors.
        const Rotor<double> R_axis_angle = Rotor<double>::fromAxisAngle(n, theta);
        const Rotor<double> R_quaternion(Eigen::Quaterniond(Eigen::AngleAxisd(theta, n)));
        std::cout << "Rotor::fromAxisAngle(n, theta): " << R_axis_angle << "\n";
        log.add("fromAxisAngle against the closed form", maxAbsDiff(R_axis_angle.vector(), rotorClosedForm(n, theta)));
        log.add("Rotor(quaternion) against the closed form", maxAbsDiff(R_quaternion.vector(), rotorClosedForm(n, theta)));
        // The convention of the brief: Rotor({1, 0, 0}, a) turns by +a about +z.
        const Rotor<double> Rz(Rotor<double>::Generator{ 1.0, 0.0, 0.0 }, 0.8);
        log.add("Rotor({1,0,0}, a) against Eigen rotation about +z",
                maxAbsDiff(Rz.toRotationMatrix(), Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix()));

        std::cout << "\n=== Rotor log ===\n";
        const Rotor<double>::Generator B_log = R.log();
        std::cout << "log(R): " << B_log << "\n";
        std::cout << "angle of R: " << R.angle() << "\n";
        log.add("log(exp(B)) = B", maxAbsDiff(B_log.vector(), B.vector()));
        log.add("angle() = theta", std::abs(R.angle() - theta));
        log.add("exp(log(R)) = R", maxAbsDiff(Rotor<double>::exp(B_log).vector(), R.vector()));
        // Rotations by more than pi: log returns the shorter rotation, by 2 pi - theta about -n.
        const double big = 4.0;
        const Rotor<double>::Generator B_big(big * n.z(), -big * n.y(), big * n.x());
        const Rotor<double> R_big = Rotor<double>::exp(B_big);
        const Rotor<double>::Generator B_big_log = R_big.log();
        std::cout << "log(exp(B)) for theta = 4: " << B_big_log << "\n";
        log.add("log of a rotation by 4 rad = rotation by 4 - 2 pi",
                maxAbsDiff(B_big_log.vector(), Eigen::Vector3d(B_big.vector() * (big - 2.0 * std::numbers::pi) / big)));
        log.add("exp(log(R)) is the same rotation for theta = 4",
                maxAbsDiff(Rotor<double>::exp(B_big_log).toRotationMatrix(), Eigen::AngleAxisd(big, n).toRotationMatrix()));
        // Tiny angles use Taylor series in exp and log; the result matches the closed form.
        const double tiny = 1e-5;
        const Rotor<double>::Generator B_tiny(tiny * n.z(), -tiny * n.y(), tiny * n.x());
        const Rotor<double> R_tiny = Rotor<double>::exp(B_tiny);
        std::cout << "exp(B) for theta = 1e-5: " << R_tiny << "\n";
        log.add("exp(B) for theta = 1e-5", maxAbsDiff(R_tiny.vector(), rotorClosedForm(n, tiny)));
        log.add("log(exp(B)) / theta for theta = 1e-5", maxAbsDiff(R_tiny.log().vector(), B_tiny.vector()) / tiny);

        std::cout << "\n=== Translator = exp(generator) ===\n";
        const Eigen::Vector3d t(0.3, -1.2, 2.0);
        const Translator<double>::Generator t_generator(t.x(), t.y(), t.z());
        const Translator<double> T = Translator<double>::exp(t_generator);
        std::cout << "generator t: " << t_generator << "\n";
        std::cout << "T = exp(t): " << T << "\n";
        log.add("exp(t) against 1 - 0.5 t ei", maxAbsDiff(T.vector(), Eigen::Vector4d(1.0, -0.5 * t.x(), -0.5 * t.y(), -0.5 * t.z())));
        const Translator<double>::Generator t_log = T.log();
        std::cout << "log(T): " << t_log << "\n";
        log.add("log(exp(t)) = t", maxAbsDiff(t_log.vector(), t));
        log.add("getTranslation() = t", maxAbsDiff(T.getTranslation(), t));
        // A translator moves the origin e0 to the point t.
        const Point<double> moved_origin = T.apply(Point<double>());
        std::cout << "T e0 ~T: " << moved_origin << "\n";
        log.add("T e0 ~T = P(t)", maxAbsDiff(moved_origin.getEuclideanPoint(), t));

        std::cout << "\n=== Motor = exp(generator) ===\n";
        // A screw motion: rotation about an axis combined with a translation.
        const Motor<double>::Generator g(0.4, -0.7, 0.9, 0.5, -1.0, 1.5);
        const Motor<double> M = Motor<double>::exp(g);
        std::cout << "generator g: " << g << "\n";
        std::cout << "M = exp(g): " << M << "\n";
        const Eigen::Matrix4d expected_M = twistMatrix(g).exp();
        std::cout << "M as a matrix:\n" << M.toTransformationMatrix() << "\n";
        log.add("exp(g) against Eigen's matrix exponential of the twist", maxAbsDiff(M.toTransformationMatrix(), expected_M));
        log.add("M ~M = 1", maxAbsDiff((M * M.reverse()).evaluate().vector(), Eigen::Matrix<double, 8, 1>::Unit(0)));
        const Motor<double>::Generator g_log = M.log();
        std::cout << "log(M): " << g_log << "\n";
        log.add("log(exp(g)) = g", maxAbsDiff(g_log.vector(), g.vector()));
        log.add("exp(log(M)) = M", maxAbsDiff(Motor<double>::exp(g_log).vector(), M.vector()));
        // log(M) against Eigen's matrix logarithm of the transform.
        const Eigen::Matrix4d xi = M.toTransformationMatrix().log();
        const Eigen::Matrix<double, 6, 1> g_from_eigen =
          (Eigen::Matrix<double, 6, 1>() << xi(1, 0), -xi(0, 2), xi(2, 1), xi(0, 3), xi(1, 3), xi(2, 3)).finished();
        log.add("log(M) against Eigen's matrix logarithm", maxAbsDiff(g_log.vector(), g_from_eigen));

        // Pure rotations and translations give the rotor and translator conventions.
        const Motor<double> M_rotation = Motor<double>::exp(Motor<double>::Generator(0.8, 0.0, 0.0, 0.0, 0.0, 0.0));
        const Motor<double> M_translation = Motor<double>::exp(Motor<double>::Generator(0.0, 0.0, 0.0, t.x(), t.y(), t.z()));
        std::cout << "exp((0.8, 0, 0, 0, 0, 0)): " << M_rotation << "\n";
        std::cout << "exp((0, 0, 0, t)): " << M_translation << "\n";
        Eigen::Matrix<double, 8, 1> rotation_closed_form = Eigen::Matrix<double, 8, 1>::Zero();
        rotation_closed_form.head<4>() = rotorClosedForm(Eigen::Vector3d::UnitZ(), 0.8);
        Eigen::Matrix<double, 8, 1> translation_closed_form = Eigen::Matrix<double, 8, 1>::Zero();
        translation_closed_form(0) = 1.0;
        translation_closed_form.segment<3>(4) = -0.5 * t;
        log.add("exp of a pure rotation generator = Rotor({1,0,0}, a)", maxAbsDiff(M_rotation.vector(), rotation_closed_form));
        log.add("exp of a pure translation generator = Translator(t)", maxAbsDiff(M_translation.vector(), translation_closed_form));

        // A motor built as Motor(T, R) (rotate, then translate) and its logarithm.
        const Motor<double> TR(T, R);
        Eigen::Isometry3d TR_eigen = Eigen::Isometry3d::Identity();
        TR_eigen.translate(t);
        TR_eigen.rotate(Eigen::AngleAxisd(theta, n));
        const Motor<double>::Generator TR_log = TR.log();
        std::cout << "log(Motor(T, R)): " << TR_log << "\n";
        log.add("Motor(T, R) against Eigen translate * rotate", maxAbsDiff(TR.toTransformationMatrix(), TR_eigen.matrix()));
        log.add("exp(log(Motor(T, R))) against Eigen", maxAbsDiff(twistMatrix(TR_log).exp().eval(), TR_eigen.matrix()));

        // A screw motion close to a half turn.
        const Motor<double>::Generator g_near_pi(3.1 * n.z(), -3.1 * n.y(), 3.1 * n.x(), 0.2, 0.4, -0.3);
        const Motor<double> M_near_pi = Motor<double>::exp(g_near_pi);
        log.add("exp(g) for angle 3.1 against Eigen", maxAbsDiff(M_near_pi.toTransformationMatrix(), twistMatrix(g_near_pi).exp().eval()));
        log.add("log(exp(g)) = g for angle 3.1", maxAbsDiff(M_near_pi.log().vector(), g_near_pi.vector()));

        std::cout << "\n=== Square root of a motor: exp(0.5 log M)^2 = M ===\n";
        const Motor<double>::Generator half_generator(0.5 * g_log);
        const Motor<double> H = Motor<double>::exp(half_generator);
        const Motor<double> HH = H * H;
        std::cout << "H = exp(0.5 log M): " << H << "\n";
        std::cout << "H * H: " << HH << "\n";
        std::cout << "M:     " << M << "\n";
        log.add("exp(0.5 log M)^2 = M", maxAbsDiff(HH.vector(), M.vector()));
        log.add("H against Eigen's exponential of half the twist", maxAbsDiff(H.toTransformationMatrix(), (0.5 * twistMatrix(g)).exp().eval()));
        log.add("H rotates by half the angle of M", std::abs(H.getRotor().angle() - 0.5 * M.getRotor().angle()));
        // More generally exp(s log M) interpolates along the screw: s = 0 is the identity, s = 1 is M.
        for (const double s : { 0.0, 0.25, 0.75, 1.0 })
        {
            const Motor<double> Ms = Motor<double>::exp(Motor<double>::Generator(s * g_log));
            std::ostringstream label;
            label << s;
            // (adding +0 turns the -0 of the identity into 0 for printing)
            std::cout << "exp(" << label.str() << " log M) translation: " << (Ms.getTranslation() + Eigen::Vector3d::Zero()).transpose() << "\n";
            log.add("exp(s log M) against Eigen for s = " + label.str(), maxAbsDiff(Ms.toTransformationMatrix(), (s * twistMatrix(g)).exp().eval()));
        }

        std::cout << "\n=== Dilator = exp(0.5 l e0i) ===\n";
        const double l = std::log(2.5);
        const Dilator<double> D = Dilator<double>::exp(l);
        std::cout << "D = exp(0.5 log(2.5) e0i): " << D << "\n";
        std::cout << "log(D): " << D.log() << ", scale: " << D.getScale() << "\n";
        log.add("Dilator exp against cosh + sinh e0i", maxAbsDiff(D.vector(), Eigen::Vector2d(std::cosh(0.5 * l), std::sinh(0.5 * l))));
        log.add("log(exp(l)) = l", std::abs(D.log() - l));
        log.add("getScale() = 2.5", std::abs(D.getScale() - 2.5));
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    std::cout << "check versor_log_exp_map: max error " << log.max_error << std::endl;
    return log.max_error < 1e-9 ? 0 : 1;
}
