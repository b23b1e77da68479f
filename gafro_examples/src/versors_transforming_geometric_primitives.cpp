// Tutorial 5: versors transforming geometric primitives.
//
// A versor V acts on any multivector X by the sandwich product X' = V X ~V. The sandwich is an
// outermorphism, V (A ^ B) ~V = (V A ~V) ^ (V B ~V), so one formula moves every primitive: moving a line
// P1 ^ P2 ^ ei is moving its points (rotations and translations leave ei as it is). V.apply(X) returns X's
// own type: a rotated Point is a Point, a translated Circle a Circle.
#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <iostream>
#include <numbers>
#include <string>

using namespace gafro;
using examples::str;

namespace
{
    const Point<double> P(1.0, 0.0, 0.0);
    const Line<double> L(Point<double>(1.0, 0.0, 0.0), Point<double>(1.0, 1.0, 0.0));
    const Circle<double> C(Point<double>(1.0, 0.0, 0.0), Point<double>(0.0, 1.0, 0.0), Point<double>(-1.0, 0.0, 0.0));
    const Plane<double> E = Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitX(), 1.0);
    const Sphere<double> S(Point<double>(1.0, 0.0, 0.0), 0.5);

    /// Each primitive moved by the versor, read back by its accessors.
    template <class Versor>
    void moveAll(const std::string &name, const Versor &V)
    {
        std::cout << "\n" << name << " = " << str(V) << "\n";
        std::cout << "  point (1, 0, 0) -> " << str(V.apply(P).getEuclideanPoint()) << "\n";
        std::cout << "  line through (1, 0, 0) along e2 -> along " << str(V.apply(L).getDirection()) << ", nearest the origin at "
                  << str(V.apply(L).getClosestPointToOrigin()) << "\n";
        std::cout << "  unit circle in z = 0 -> centre " << str(V.apply(C).getCenter()) << ", radius " << str(V.apply(C).getRadius()) << ", normal "
                  << str(V.apply(C).getPlane().getNormal()) << "\n";
        std::cout << "  plane x = 1 -> normal " << str(V.apply(E).getNormal()) << ", distance " << str(V.apply(E).getDistance()) << "\n";
        std::cout << "  sphere of radius 0.5 about (1, 0, 0) -> centre " << str(V.apply(S).getCenter()) << ", radius " << str(V.apply(S).getRadius())
                  << "\n";
    }
}  // namespace

int main()
{
    // A quarter turn about z, a translation by (0, 0, 2), and the motor of both: rotate, then translate.
    const Rotor<double> R = Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitZ(), 0.5 * std::numbers::pi);
    const Translator<double> T(Eigen::Vector3d(0.0, 0.0, 2.0));
    const Motor<double> M(T, R);
    moveAll("rotor R (a quarter turn about z)", R);
    moveAll("translator T (by (0, 0, 2))", T);
    moveAll("motor M = T R", M);
    // The same motion as an Eigen transform.
    std::cout << "  M.toIsometry():\n" << str(M.toIsometry().matrix()) << "\n";

    // A direction v ^ ei has no position: rotations turn it, translations leave it.
    const DirectionVector<double> v(1.0, 0.0, 0.0);
    std::cout << "\ndirection e1: rotated " << str(R.apply(v).toEigen()) << ", translated " << str(T.apply(v).toEigen()) << "\n";

    // Composition is the geometric product (the product of motors is a motor): M2 M moves by M, then by M2.
    const Motor<double> M2(Translator<double>(Eigen::Vector3d(1.0, 0.0, 0.0)));
    const Motor<double> M21 = M2 * M;
    std::cout << "(M2 M) applied to (1, 0, 0), M2 a translation by (1, 0, 0): " << str(M21.apply(P).getEuclideanPoint()) << "\n";
    // The inverse undoes the motion.
    std::cout << "~M applied to M P: " << str(M.inverse().apply(M.apply(P)).getEuclideanPoint()) << "\n";

    // A dilator scales by s about the origin. It is not rigid: D ei ~D = s ei, so a primitive comes back
    // with another weight, which the accessors divide out.
    const Dilator<double> D(2.0);
    moveAll("dilator D (scale 2)", D);
    std::cout << "  weight of the scaled point: " << str(D.apply(P).weight()) << "   (1 / s)\n";
    return 0;
}
