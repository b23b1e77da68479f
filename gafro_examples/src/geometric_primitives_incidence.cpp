// Tutorial 3: incidence relations of the geometric primitives.
//
// In CGA the incidences of Euclidean geometry are algebraic identities:
//   - a point X lies on a primitive A exactly when X ^ A = 0;
//   - primitives meet in the dual representation, A v B = (A* ^ B*) I: a line and a plane in a flat point,
//     two planes in a line, two spheres in a circle, a line and a sphere in a point pair;
//   - the reflection in a plane is a sandwich product, and moves every primitive at once;
//   - the inner product of two points is -0.5 times their squared distance.
// gafro offers these as meet, intersect, reflect, project and distance (Incidence.hpp); an intersection
// that does not exist is an empty std::optional.
#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <iostream>

using namespace gafro;
using examples::str;

int main()
{
    // The plane z = 1, a line through the origin, the sphere of radius 2 about the origin, a circle in z = 0.
    const Plane<double> E(Point<double>(0.0, 0.0, 1.0), Point<double>(1.0, 0.0, 1.0), Point<double>(0.0, 1.0, 1.0));
    const Line<double> L(Point<double>(0.0, 0.0, 0.0), Point<double>(1.0, 1.0, 2.0));
    const Sphere<double> S(Point<double>(0.0, 0.0, 0.0), 2.0);
    const Circle<double> C(Point<double>(2.0, 0.0, 0.0), Point<double>(0.0, 2.0, 0.0), Point<double>(-2.0, 0.0, 0.0));
    const Point<double> X(1.0, 2.0, 3.0);
    std::cout << "plane E: normal " << str(E.getNormal()) << ", distance " << str(E.getDistance()) << "\n";
    std::cout << "line L: direction " << str(L.getDirection()) << "\n";
    std::cout << "sphere S: centre " << str(S.getCenter()) << ", radius " << str(S.getRadius()) << "\n";
    std::cout << "point X: " << str(X.getEuclideanPoint()) << "\n";

    // A point on a primitive has a zero outer product with it; off it, X ^ A is the primitive through both.
    std::cout << "\nincidence\n";
    std::cout << "  Point(0.5, 0.5, 1) ^ L = " << str(Point<double>(0.5, 0.5, 1.0) ^ L) << "\n";
    std::cout << "  Point(3, -2, 1) ^ E = " << str(Point<double>(3.0, -2.0, 1.0) ^ E) << "\n";
    std::cout << "  Point(0, -2, 0) ^ C = " << str(Point<double>(0.0, -2.0, 0.0) ^ C) << "\n";
    std::cout << "  Point(0, 0, 2) ^ S = " << str(Point<double>(0.0, 0.0, 2.0) ^ S) << "\n";
    std::cout << "  X ^ L (the plane through X and L) = " << str(X ^ L) << "\n";
    // X . S* with the dual sphere of unit weight is the power 0.5 (r^2 - |x - c|^2): negative outside.
    std::cout << "  X | S* = " << str(X | S.getDual().withUnitWeight()) << "\n";

    // The nearest point of a primitive.
    std::cout << "\nprojections of X\n";
    std::cout << "  onto E: " << str(project(X, E).getEuclideanPoint()) << "\n";
    std::cout << "  onto L: " << str(project(X, L).getEuclideanPoint()) << "\n";
    std::cout << "  onto S: " << str(project(X, S).getEuclideanPoint()) << "\n";

    // The mirror image in E, for any primitive: the reflected sphere keeps its radius.
    std::cout << "\nreflections in E\n";
    std::cout << "  X: " << str(reflect(E, X).getEuclideanPoint()) << "\n";
    std::cout << "  L: direction " << str(reflect(E, L).getDirection()) << "\n";
    const Sphere<double> S_mirrored = reflect(E, S);
    std::cout << "  S: centre " << str(S_mirrored.getCenter()) << ", radius " << str(S_mirrored.getRadius()) << "\n";

    // Intersections.
    std::cout << "\nintersections\n";
    std::cout << "  meet(L, E), a flat point: " << str(meet(L, E)) << "\n";
    std::cout << "  intersect(L, E): " << str(intersect(L, E)->getEuclideanPoint()) << "\n";
    const auto EE = intersect(E, Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitX(), 0.5));
    std::cout << "  E and the plane x = 0.5: a line along " << str(EE->getDirection()) << " through " << str(EE->getClosestPointToOrigin()) << "\n";
    const auto SS = intersect(S, Sphere<double>(Point<double>(2.0, 0.0, 0.0), 2.0));
    std::cout << "  S and the sphere of radius 2 about (2, 0, 0): a circle, centre " << str(SS->getCenter()) << ", radius " << str(SS->getRadius())
              << "\n";
    const auto [A, B] = intersect(L, S)->getPoints();
    std::cout << "  L and S: the points " << str(A.getEuclideanPoint()) << " and " << str(B.getEuclideanPoint()) << "\n";
    // Parallel flats, and a line that misses the sphere, do not meet.
    const Line<double> parallel(Point<double>(0.0, 0.0, 3.0), Point<double>(1.0, 0.0, 3.0));
    std::cout << "  a line parallel to E meets it: " << std::boolalpha << intersect(parallel, E).has_value() << "\n";
    std::cout << "  the line through (0, 0, 3) along e1 meets S: " << intersect(parallel, S).has_value() << "\n";

    // Distances: signed for the plane (the side of the normal is positive) and the sphere (outside positive).
    std::cout << "\ndistances of X\n";
    std::cout << "  to Point(1, 2, 0): " << str(distance(X, Point<double>(1.0, 2.0, 0.0))) << "\n";
    std::cout << "  to E: " << str(distance(X, E)) << ",  to L: " << str(distance(X, L)) << ",  to S: " << str(distance(X, S)) << "\n";
    return 0;
}
