// Tutorial 2: the geometric primitives of conformal geometric algebra.
//
// A Euclidean point x is the null vector P(x) = e0 + x + 0.5 |x|^2 ei, and the other primitives are outer
// products of points. The outer product of k points is the round through them; the factor ei (the point
// at infinity) makes it flat:
//     point pair  P1 ^ P2            line   P1 ^ P2 ^ ei
//     circle      P1 ^ P2 ^ P3       plane  P1 ^ P2 ^ P3 ^ ei
//     sphere      P1 ^ P2 ^ P3 ^ P4
// gafro has a class for each, whose constructor is that outer product and whose accessors read back the
// Euclidean parameters.
#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    const Multivector<double, blades::ei> ei(Eigen::Matrix<double, 1, 1>(1.0));
    const Eigen::Vector3d x1(1.0, 0.0, 0.0), x2(0.0, 1.0, 0.0), x3(0.0, 0.0, 1.0);

    // A point and its definition; a multiple of it is the same point (getEuclideanPoint divides by the weight).
    const Point<double> P1(x1), P2(x2), P3(x3);
    std::cout << "point       P1 = " << str(P1) << "\n";
    std::cout << "            e0 + x1 + 0.5 |x1|^2 ei = " << str(Point<double>() + Vector<double>(x1) + 0.5 * x1.squaredNorm() * ei) << "\n";
    std::cout << "            (3 P1).getEuclideanPoint() = " << str(Point<double>(3.0 * P1).getEuclideanPoint()) << "\n";
    // Points are null, and P1 . P2 = -0.5 |x1 - x2|^2.
    std::cout << "            P1 | P1 = " << str(P1 | P1) << ",  P1 | P2 = " << str(P1 | P2) << "\n";

    // A point pair: the two points back, its centre and radius.
    const PointPair<double> pair(P1, P2);
    const auto [Q1, Q2] = pair.getPoints();
    std::cout << "\npoint pair  P1 ^ P2 = " << str(pair) << "\n";
    std::cout << "            points " << str(Q1.getEuclideanPoint()) << " and " << str(Q2.getEuclideanPoint()) << ", centre "
              << str(pair.getCenter()) << ", radius " << str(pair.getRadius()) << "\n";

    // A line: its direction and moment x1 x d (Pluecker coordinates), and the point nearest to the origin.
    const Line<double> line(P1, P2);
    std::cout << "\nline        P1 ^ P2 ^ ei = " << str(line) << "\n";
    std::cout << "            direction " << str(line.getDirection()) << ", moment " << str(line.getMoment()) << ", closest point to the origin "
              << str(line.getClosestPointToOrigin()) << "\n";

    // A circle: centre, radius, and the plane it lies in.
    const Circle<double> circle(P1, P2, P3);
    std::cout << "\ncircle      P1 ^ P2 ^ P3 = " << str(circle) << "\n";
    std::cout << "            centre " << str(circle.getCenter()) << ", radius " << str(circle.getRadius()) << ", plane normal "
              << str(circle.getPlane().getNormal()) << "\n";

    // A plane: the unit normal n and the distance d of {x : n.x = d}; the same plane from n and d.
    const Plane<double> plane(P1, P2, P3);
    std::cout << "\nplane       P1 ^ P2 ^ P3 ^ ei = " << str(plane) << "\n";
    std::cout << "            normal " << str(plane.getNormal()) << ", distance " << str(plane.getDistance()) << "\n";
    const Plane<double> floor = Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.5);
    std::cout << "            Plane::fromNormalAndDistance(e3, 0.5) = " << str(floor) << "\n";

    // A sphere through four points, and the same sphere from its centre and radius.
    const Eigen::Vector3d c(0.5, -1.0, 2.0);
    const double r = 1.5;
    const Sphere<double> sphere(Point<double>(Eigen::Vector3d(c + r * Eigen::Vector3d::UnitX())), Point<double>(Eigen::Vector3d(c + r * Eigen::Vector3d::UnitY())),
                                Point<double>(Eigen::Vector3d(c + r * Eigen::Vector3d::UnitZ())), Point<double>(Eigen::Vector3d(c - r * Eigen::Vector3d::UnitX())));
    std::cout << "\nsphere      S1 ^ S2 ^ S3 ^ S4 = " << str(sphere) << "\n";
    std::cout << "            centre " << str(sphere.getCenter()) << ", radius " << str(sphere.getRadius()) << "\n";
    // Its dual is the centre point shifted along ei by the radius: C - 0.5 r^2 ei (up to weight).
    std::cout << "            dual, with unit weight: " << str(sphere.getDual().withUnitWeight()) << "\n";
    std::cout << "            Sphere(Point(c), r) = " << str(Sphere<double>(Point<double>(c), r)) << "\n";
    return 0;
}
