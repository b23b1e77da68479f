// Tutorial 4: versors as exponentials of bivectors, and their logarithms.
//
// The rigid body motions of CGA are even versors, each the exponential of a bivector, its generator:
//   - a rotor       R = exp(-B / 2) = cos(theta / 2) - sin(theta / 2) B / theta, for a Euclidean bivector B
//                   of norm theta; B = n_z e12 - n_y e13 + n_x e23 turns by theta about the unit axis n;
//   - a translator  T = exp(-t ei / 2) = 1 - 0.5 t ei (the series ends: ei^2 = 0);
//   - a motor       M = exp(-(B + t ei) / 2), the screw motion of the twist with angular part B and linear
//                   part t. Motor::Generator holds (e12, e13, e23, e1i, e2i, e3i).
// The logarithm inverts the exponential, which makes versors usable for interpolation and optimisation:
// exp(s log M) moves along the screw of M.
#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace gafro;
using examples::str;

int main()
{
    const double pi = std::numbers::pi;

    // A rotor: a quarter turn about z (B = theta e12), its logarithm and its angle.
    const Rotor<double>::Generator B(0.5 * pi, 0.0, 0.0);
    const Rotor<double> R = Rotor<double>::exp(B);
    std::cout << "rotor\n";
    std::cout << "  B = " << str(B) << "\n";
    std::cout << "  R = exp(B) = " << str(R) << "   (cos(pi/4) - sin(pi/4) e12)\n";
    std::cout << "  log(R) = " << str(R.log()) << ",  angle " << str(R.angle()) << "\n";
    std::cout << "  as a rotation matrix:\n" << str(R.toRotationMatrix()) << "\n";
    std::cout << "  Rotor::fromAxisAngle(e3, pi/2) = " << str(Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitZ(), 0.5 * pi)) << "\n";
    // A turn by more than pi: the logarithm returns the shorter turn the other way, by 2 pi - 4.
    std::cout << "  log(exp(4 e12)) = " << str(Rotor<double>::exp(Rotor<double>::Generator(4.0, 0.0, 0.0)).log()) << "\n";

    // A translator: the series stops after the linear term.
    const Translator<double> T = Translator<double>::exp(Translator<double>::Generator(1.0, 2.0, 3.0));
    std::cout << "\ntranslator\n";
    std::cout << "  T = exp(e1i + 2 e2i + 3 e3i) = " << str(T) << "\n";
    std::cout << "  log(T) = " << str(T.log()) << ",  translation " << str(T.getTranslation()) << "\n";
    std::cout << "  T e0 ~T = " << str(T.apply(Point<double>())) << "   (the point (1, 2, 3))\n";

    // A motor: a screw motion, a quarter turn about z combined with a translation along x and z.
    const Motor<double>::Generator g(0.5 * pi, 0.0, 0.0, 1.0, 0.0, 2.0);
    const Motor<double> M = Motor<double>::exp(g);
    std::cout << "\nmotor\n";
    std::cout << "  g = " << str(g) << "\n";
    std::cout << "  M = exp(g) = " << str(M) << "\n";
    std::cout << "  log(M) = " << str(M.log()) << "\n";
    std::cout << "  as a 4x4 matrix:\n" << str(M.toTransformationMatrix()) << "\n";
    // Motor(T, R) rotates, then translates; its logarithm is the twist of that screw.
    std::cout << "  log(Motor(T, R)) = " << str(Motor<double>(T, R).log()) << "\n";

    // The square root of a motor, exp(0.5 log M): applied twice it is M.
    const Motor<double> H = Motor<double>::exp(Motor<double>::Generator(0.5 * M.log()));
    std::cout << "\nH = exp(0.5 log M) = " << str(H) << "\n";
    std::cout << "H * H = " << str(H * H) << "\n";
    // exp(s log M) for s from 0 to 1 interpolates along the screw: the identity, then H, then M.
    for (const double s : { 0.0, 0.25, 0.5, 0.75, 1.0 })
    {
        const Motor<double> Ms = Motor<double>::exp(Motor<double>::Generator(s * M.log()));
        std::cout << "  s = " << str(s) << ": translation " << str(Ms.getTranslation()) << ", angle " << str(Ms.getRotor().angle()) << "\n";
    }

    // A dilator scales about the origin: D = exp(0.5 l e0i) = cosh(l / 2) + sinh(l / 2) e0i scales by e^l.
    const Dilator<double> D = Dilator<double>::exp(std::log(2.0));
    std::cout << "\ndilator D = exp(0.5 log(2) e0i) = " << str(D) << ",  log " << str(D.log()) << ",  scale " << str(D.getScale()) << "\n";
    return 0;
}
