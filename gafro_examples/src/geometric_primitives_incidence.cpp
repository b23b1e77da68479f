// Tutorial 3: incidence relations of geometric primitives.
//
// In CGA the incidence relations of Euclidean geometry become algebraic identities:
//   - a point X lies on a primitive A (a line, circle, plane, sphere, ...) exactly when X ^ A = 0;
//   - the intersection (meet) of two primitives is computed in the dual representation,
//         A v B = (A* ^ B*) I,
//     so a line meets a plane in a flat point, two planes in a line, two spheres in a circle and a line
//     and a sphere in a point pair;
//   - the reflection of any object X in a plane with dual vector p is the sandwich (-1)^k p X p^-1,
//     which is an outermorphism: reflecting a line is reflecting the points it is made of;
//   - the inner product of two points is -0.5 times their squared distance.
// gafro offers these as meet, intersect, reflect, project and distance (Incidence.hpp). This program
// applies each of them and compares the result with the Euclidean closed form computed with Eigen.

#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <string>

using namespace gafro;
using examples::ErrorLog;
using examples::maxAbsDiff;

namespace
{


    std::string str(const Eigen::Vector3d &v)
    {
        return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) + ")";
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        const Multivector<double, blades::ei> ei(Eigen::Matrix<double, 1, 1>(1.0));

        // A plane through three points, with its unit normal n and distance delta: {x : n.x = delta}.
        const Eigen::Vector3d x1(1.0, 0.5, -0.2), x2(-0.4, 2.0, 0.3), x3(0.7, -1.0, 1.1);
        const Plane<double> E{ Point<double>(x1), Point<double>(x2), Point<double>(x3) };
        const Eigen::Vector3d n = (x2 - x1).cross(x3 - x1).normalized();
        const double delta = n.dot(x1);

        // A line through a1 and a2 with unit direction d.
        const Eigen::Vector3d a1(-1.0, 0.5, 0.3), a2(2.0, 1.0, -0.5);
        const Line<double> L{ Point<double>(a1), Point<double>(a2) };
        const Eigen::Vector3d d = (a2 - a1).normalized();

        // A sphere of centre c and radius r, a circle through three points, and a free point X.
        const Eigen::Vector3d c(0.5, -1.0, 2.0);
        const double r = 1.5;
        const Sphere<double> S(Point<double>(c), r);
        const Circle<double> C{ Point<double>(x1), Point<double>(x2), Point<double>(x3) };
        const Eigen::Vector3d x(1.5, -0.5, 2.5);
        const Point<double> X(x);

        std::cout << "plane E: " << E << "\n";
        std::cout << "line L: " << L << "\n";
        std::cout << "sphere S: " << S << "\n";
        std::cout << "point X: " << X << "\n";

        std::cout << "\n=== Incidence: X ^ A = 0 for a point on A ===\n";
        // A point on the line, a1 + s (a2 - a1).
        const Point<double> on_line(Eigen::Vector3d(a1 + 0.37 * (a2 - a1)));
        const auto on_line_wedge = (on_line ^ L).evaluate();
        std::cout << "point on L ^ L: " << on_line_wedge << "\n";
        log.add("point on line: P ^ L = 0", on_line_wedge.maxAbsCoefficient());
        // A point off the line gives a nonzero plane: X ^ L is the plane through X and L.
        std::cout << "X ^ L (X off the line, the plane through X and L): " << (X ^ L) << "\n";
        // A point on the plane, x1 + s (x2 - x1) + t (x3 - x1).
        const Point<double> on_plane(Eigen::Vector3d(x1 + 0.3 * (x2 - x1) - 0.8 * (x3 - x1)));
        const auto on_plane_wedge = (on_plane ^ E).evaluate();
        std::cout << "point on E ^ E: " << on_plane_wedge << "\n";
        log.add("point on plane: P ^ E = 0", on_plane_wedge.maxAbsCoefficient());
        std::cout << "X ^ E (X off the plane): " << (X ^ E) << "\n";
        // A point on the circle: centre + radius (cos t u + sin t v) with u, v orthonormal in its plane.
        const Eigen::Vector3d ca = x1 - x3, cb = x2 - x3;
        const Eigen::Vector3d circle_center =
          x3 + (ca.squaredNorm() * cb - cb.squaredNorm() * ca).cross(ca.cross(cb)) / (2.0 * ca.cross(cb).squaredNorm());
        const double circle_radius = (x1 - circle_center).norm();
        const Eigen::Vector3d u = (x1 - circle_center).normalized();
        const Eigen::Vector3d v = n.cross(u);
        const Point<double> on_circle(Eigen::Vector3d(circle_center + circle_radius * (std::cos(2.0) * u + std::sin(2.0) * v)));
        const auto on_circle_wedge = (on_circle ^ C).evaluate();
        std::cout << "point on C ^ C: " << on_circle_wedge << "\n";
        log.add("point on circle: P ^ C = 0", on_circle_wedge.maxAbsCoefficient());
        // A point on the sphere.
        const Point<double> on_sphere(Eigen::Vector3d(c + r * Eigen::Vector3d(-0.2, 0.9, 0.4).normalized()));
        const auto on_sphere_wedge = (on_sphere ^ S).evaluate();
        std::cout << "point on S ^ S: " << on_sphere_wedge << "\n";
        log.add("point on sphere: P ^ S = 0", on_sphere_wedge.maxAbsCoefficient());
        // For a point off the sphere the inner product with the normalised dual sphere S* = C - 0.5 r^2 ei
        // is the power of the point, X.S* = 0.5 (r^2 - |x - c|^2): zero on, positive inside, negative outside.
        const Point<double> S_dual = S.getDual().normalized();
        const double power = (X | S_dual).evaluate().get<blades::scalar>();
        std::cout << "X | S* (power of X): " << power << "\n";
        log.add("X | S* against 0.5 (r^2 - |x - c|^2)", std::abs(power - 0.5 * (r * r - (x - c).squaredNorm())));

        std::cout << "\n=== Projections ===\n";
        // Onto the plane: x - (n.x - delta) n.
        const Point<double> X_on_E = project(X, E);
        const Eigen::Vector3d expected_on_E = x - (n.dot(x) - delta) * n;
        std::cout << "project(X, E): " << str(X_on_E.getEuclideanPoint()) << "\n";
        log.add("projection onto plane", maxAbsDiff(X_on_E.getEuclideanPoint(), expected_on_E));
        log.add("projection lies on the plane: P ^ E = 0", (X_on_E ^ E).evaluate().maxAbsCoefficient());
        // Onto the line: a1 + d (d.(x - a1)).
        const Point<double> X_on_L = project(X, L);
        const Eigen::Vector3d expected_on_L = a1 + d * d.dot(x - a1);
        std::cout << "project(X, L): " << str(X_on_L.getEuclideanPoint()) << "\n";
        log.add("projection onto line", maxAbsDiff(X_on_L.getEuclideanPoint(), expected_on_L));
        log.add("projection lies on the line: P ^ L = 0", (X_on_L ^ L).evaluate().maxAbsCoefficient());
        // Onto the sphere: c + r (x - c) / |x - c|.
        const Point<double> X_on_S = project(X, S);
        const Eigen::Vector3d expected_on_S = c + r * (x - c).normalized();
        std::cout << "project(X, S): " << str(X_on_S.getEuclideanPoint()) << "\n";
        log.add("projection onto sphere", maxAbsDiff(X_on_S.getEuclideanPoint(), expected_on_S));
        log.add("projection lies on the sphere: P ^ S = 0", (X_on_S ^ S).evaluate().maxAbsCoefficient());

        std::cout << "\n=== Reflections in the plane E ===\n";
        // The mirror image of a point: x - 2 (n.x - delta) n.
        const auto mirror = [&](const Eigen::Vector3d &y) -> Eigen::Vector3d { return y - 2.0 * (n.dot(y) - delta) * n; };
        const Point<double> X_reflected = reflect(E, X);
        std::cout << "reflect(E, X): " << X_reflected << " = point " << str(X_reflected.getEuclideanPoint()) << "\n";
        log.add("reflected point", maxAbsDiff(X_reflected.getEuclideanPoint(), mirror(x)));
        // The reflection is an outermorphism: the reflected line is the line through the reflected points.
        const Line<double> L_reflected = reflect(E, L);
        const Line<double> L_from_mirrored_points{ Point<double>(mirror(a1)), Point<double>(mirror(a2)) };
        std::cout << "reflect(E, L): " << L_reflected << "\n";
        std::cout << "line through the mirrored a1, a2: " << L_from_mirrored_points << "\n";
        log.add("reflected line against the line through the mirrored points", (L_reflected - L_from_mirrored_points).evaluate().maxAbsCoefficient());
        log.add("reflected line direction against d - 2 (n.d) n", maxAbsDiff(L_reflected.getDirection(), Eigen::Vector3d(d - 2.0 * n.dot(d) * n)));
        // A reflected sphere has the mirrored centre and the same radius.
        const Sphere<double> S_reflected = reflect(E, S);
        std::cout << "reflect(E, S): centre " << str(S_reflected.getCenter()) << ", radius " << S_reflected.getRadius() << "\n";
        log.add("reflected sphere centre", maxAbsDiff(S_reflected.getCenter(), mirror(c)));
        log.add("reflected sphere radius", std::abs(S_reflected.getRadius() - r));

        std::cout << "\n=== Intersections ===\n";
        // Line and plane. The meet is a flat point w (e0 + x) ^ ei; intersect() returns x as a Point.
        std::cout << "meet(L, E) (a flat point): " << meet(L, E) << "\n";
        const auto LE = intersect(L, E);
        const Eigen::Vector3d expected_LE = a1 + d * (delta - n.dot(a1)) / n.dot(d);
        if (LE)
        {
            std::cout << "intersect(L, E): " << str(LE->getEuclideanPoint()) << "\n";
            log.add("line-plane intersection", maxAbsDiff(LE->getEuclideanPoint(), expected_LE));
        }
        else
        {
            std::cout << "intersect(L, E): none (unexpected)\n";
            log.add("line-plane intersection exists", 1.0);
        }
        // A line parallel to the plane does not meet it.
        const Line<double> parallel(Point<double>(a1), Point<double>(Eigen::Vector3d(a1 + (x2 - x1))));
        const bool parallel_meets = intersect(parallel, E).has_value();
        std::cout << "intersect(line parallel to E, E): " << (parallel_meets ? "a point (unexpected)" : "none") << "\n";
        log.add("parallel line and plane do not intersect", parallel_meets ? 1.0 : 0.0);

        // Two planes meet in a line along n1 x n2. Its point closest to the origin lies in the span of
        // the normals: p = ((d1 - d2 k) n1 + (d2 - d1 k) n2) / (1 - k^2) with k = n1.n2.
        const Eigen::Vector3d n2 = Eigen::Vector3d(-0.3, 1.0, 0.2).normalized();
        const double delta2 = -0.4;
        const Plane<double> E2 = Plane<double>::fromNormalAndDistance(n2, delta2);
        const auto EE = intersect(E, E2);
        if (EE)
        {
            const double k = n.dot(n2);
            const Eigen::Vector3d expected_point = ((delta - delta2 * k) * n + (delta2 - delta * k) * n2) / (1.0 - k * k);
            const Eigen::Vector3d axis = n.cross(n2).normalized();
            std::cout << "intersect(E, E2): " << *EE << "\n";
            std::cout << "  direction " << str(EE->getDirection()) << ", closest point to the origin " << str(EE->getClosestPointToOrigin()) << "\n";
            log.add("plane-plane line direction against n1 x n2 (up to sign)",
                    std::min(maxAbsDiff(EE->getDirection(), axis), maxAbsDiff(EE->getDirection(), Eigen::Vector3d(-axis))));
            log.add("plane-plane line point against the closed form", maxAbsDiff(EE->getClosestPointToOrigin(), expected_point));
        }
        else
        {
            std::cout << "intersect(E, E2): none (unexpected)\n";
            log.add("plane-plane intersection exists", 1.0);
        }
        const bool parallel_planes_meet = intersect(E, Plane<double>::fromNormalAndDistance(n, delta + 1.0)).has_value();
        std::cout << "intersect(E, parallel plane): " << (parallel_planes_meet ? "a line (unexpected)" : "none") << "\n";
        log.add("parallel planes do not intersect", parallel_planes_meet ? 1.0 : 0.0);

        // Two spheres meet in a circle in the plane orthogonal to c2 - c1. With D = |c2 - c1| its centre is
        // at distance a = (D^2 + r1^2 - r2^2) / (2 D) from c1, and its radius is sqrt(r1^2 - a^2).
        const Eigen::Vector3d c2(1.5, 0.0, 2.5);
        const double r2 = 1.2;
        const Sphere<double> S2(Point<double>(c2), r2);
        const auto SS = intersect(S, S2);
        if (SS)
        {
            const double D = (c2 - c).norm();
            const double along = (D * D + r * r - r2 * r2) / (2.0 * D);
            const Eigen::Vector3d axis = (c2 - c) / D;
            const Eigen::Vector3d expected_center = c + along * axis;
            const double expected_radius = std::sqrt(r * r - along * along);
            std::cout << "intersect(S, S2): " << *SS << "\n";
            std::cout << "  centre " << str(SS->getCenter()) << ", radius " << SS->getRadius() << ", plane normal "
                      << str(SS->getPlane().getNormal()) << "\n";
            log.add("sphere-sphere circle centre", maxAbsDiff(SS->getCenter(), expected_center));
            log.add("sphere-sphere circle radius", std::abs(SS->getRadius() - expected_radius));
            log.add("sphere-sphere circle plane normal (up to sign)",
                    std::min(maxAbsDiff(SS->getPlane().getNormal(), axis), maxAbsDiff(SS->getPlane().getNormal(), Eigen::Vector3d(-axis))));
            // Any point of the closed-form circle lies on the computed one.
            const Eigen::Vector3d w1 = axis.unitOrthogonal();
            const Point<double> on_intersection(Eigen::Vector3d(expected_center + expected_radius * w1));
            log.add("point of the closed-form circle: P ^ (S v S2) = 0", (on_intersection ^ *SS).evaluate().maxAbsCoefficient());
        }
        else
        {
            std::cout << "intersect(S, S2): none (unexpected)\n";
            log.add("sphere-sphere intersection exists", 1.0);
        }
        const bool far_spheres_meet = intersect(S, Sphere<double>(Point<double>(Eigen::Vector3d(c + Eigen::Vector3d(5.0, 0.0, 0.0))), 1.0)).has_value();
        std::cout << "intersect(S, distant sphere): " << (far_spheres_meet ? "a circle (unexpected)" : "none") << "\n";
        log.add("distant spheres do not intersect", far_spheres_meet ? 1.0 : 0.0);

        // A line b + t e (unit e) meets the sphere where t^2 + 2 t e.(b - c) + |b - c|^2 - r^2 = 0.
        const Eigen::Vector3d b = c + Eigen::Vector3d(0.3, 0.2, 0.0);
        const Eigen::Vector3d e = Eigen::Vector3d(1.0, 0.5, -0.2).normalized();
        const Line<double> through(Point<double>(b), Point<double>(Eigen::Vector3d(b + e)));
        const auto LS = intersect(through, S);
        if (LS)
        {
            const double half_b = e.dot(b - c);
            const double root = std::sqrt(half_b * half_b - ((b - c).squaredNorm() - r * r));
            const Eigen::Vector3d t1 = b + (-half_b - root) * e;
            const Eigen::Vector3d t2 = b + (-half_b + root) * e;
            const auto [Q1, Q2] = LS->getPoints();
            std::cout << "intersect(line, S): " << *LS << "\n";
            std::cout << "  points " << str(Q1.getEuclideanPoint()) << " and " << str(Q2.getEuclideanPoint()) << "\n";
            const double same_order = std::max(maxAbsDiff(Q1.getEuclideanPoint(), t1), maxAbsDiff(Q2.getEuclideanPoint(), t2));
            const double swapped = std::max(maxAbsDiff(Q1.getEuclideanPoint(), t2), maxAbsDiff(Q2.getEuclideanPoint(), t1));
            log.add("line-sphere points against the roots", std::min(same_order, swapped));
            log.add("line-sphere points lie on the line and the sphere",
                    std::max({ (Q1 ^ through).evaluate().maxAbsCoefficient(), (Q2 ^ through).evaluate().maxAbsCoefficient(),
                               (Q1 ^ S).evaluate().maxAbsCoefficient(), (Q2 ^ S).evaluate().maxAbsCoefficient() }));
        }
        else
        {
            std::cout << "intersect(line, S): none (unexpected)\n";
            log.add("line-sphere intersection exists", 1.0);
        }
        const Line<double> missing(Point<double>(Eigen::Vector3d(c + Eigen::Vector3d(0.0, 0.0, 3.0))),
                                   Point<double>(Eigen::Vector3d(c + Eigen::Vector3d(1.0, 0.0, 3.0))));
        const bool missing_meets = intersect(missing, S).has_value();
        std::cout << "intersect(line missing S, S): " << (missing_meets ? "a point pair (unexpected)" : "none") << "\n";
        log.add("a line missing the sphere does not intersect it", missing_meets ? 1.0 : 0.0);

        std::cout << "\n=== Distances ===\n";
        // Point to point: from the inner product, sqrt(-2 P.Q).
        const Eigen::Vector3d y(-0.5, 1.5, 0.0);
        const double dPP = distance(X, Point<double>(y));
        std::cout << "distance(X, Y): " << dPP << "\n";
        log.add("point-point distance", std::abs(dPP - (x - y).norm()));
        // Signed distance to the plane, n.x - delta.
        const double dPE = distance(X, E);
        std::cout << "distance(X, E): " << dPE << "\n";
        log.add("point-plane distance", std::abs(dPE - (n.dot(x) - delta)));
        // Distance to the line, |(x - a1) x d|.
        const double dPL = distance(X, L);
        std::cout << "distance(X, L): " << dPL << "\n";
        log.add("point-line distance", std::abs(dPL - (x - a1).cross(d).norm()));
        // Signed distance to the sphere surface, |x - c| - r.
        const double dPS = distance(X, S);
        std::cout << "distance(X, S): " << dPS << "\n";
        log.add("point-sphere distance", std::abs(dPS - ((x - c).norm() - r)));
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    std::cout << "check geometric_primitives_incidence: max error " << log.max_error << std::endl;
    return log.max_error < 1e-9 ? 0 : 1;
}
