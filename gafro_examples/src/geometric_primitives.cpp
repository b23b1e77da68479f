// Tutorial 2: the geometric primitives of conformal geometric algebra.
//
// In CGA a Euclidean point x is represented by the null vector
//     P(x) = e0 + x + 0.5 |x|^2 ei,
// and the other primitives are outer products of points. The outer product of k points is the
// "round" through them, and adding the point at infinity ei as a factor makes it "flat":
//     point pair  P1 ^ P2              (a 0-sphere: two points)
//     line        P1 ^ P2 ^ ei         (the circle through P1, P2 and infinity)
//     circle      P1 ^ P2 ^ P3
//     plane       P1 ^ P2 ^ P3 ^ ei    (the sphere through P1, P2, P3 and infinity)
//     sphere      P1 ^ P2 ^ P3 ^ P4
// A point X lies on such a blade A exactly when X ^ A = 0 (see geometric_primitives_incidence.cpp).
//
// gafro has a class for each primitive. This program constructs each one both from its algebraic
// definition with outer products and with the class constructor, shows that the two are equal, and
// reads back the Euclidean parameters with the accessors, comparing them with closed forms computed
// with Eigen.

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


    /// The outer-product definitions and the constructors are the same formula, so their difference
    /// shows the equality but is not an independent numerical check: it is printed, not logged.
    template <class A, class B>
    void showSame(const std::string &label, const A &definition, const B &constructed)
    {
        std::cout << "  " << label << " (definition - constructor), max abs coefficient: "
                  << (definition - constructed).evaluate().maxAbsCoefficient() << "\n";
    }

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
        // The point at infinity and the origin as one-blade multivectors.
        const Multivector<double, blades::ei> ei(Eigen::Matrix<double, 1, 1>(1.0));
        const Multivector<double, blades::e0> e0(Eigen::Matrix<double, 1, 1>(1.0));

        // Four Euclidean points used throughout.
        const Eigen::Vector3d x1(1.0, 0.5, -0.2);
        const Eigen::Vector3d x2(-0.4, 2.0, 0.3);
        const Eigen::Vector3d x3(0.7, -1.0, 1.1);

        std::cout << "=== Point ===\n";
        // The algebraic definition e0 + x + 0.5 |x|^2 ei, written as a sum of multivectors.
        const Vector<double> x1_vector(x1);
        const Point<double> P1_definition = e0 + x1_vector + (0.5 * x1.squaredNorm()) * ei;
        const Point<double> P1(x1);
        const Point<double> P2(x2);
        const Point<double> P3(x3);
        std::cout << "P1 = e0 + x1 + 0.5 |x1|^2 ei: " << P1_definition << "\n";
        std::cout << "P1 = Point(x1):                " << P1 << "\n";
        log.add("Point(x1) against e0 + x1 + 0.5 |x1|^2 ei", (P1_definition - P1).evaluate().maxAbsCoefficient());
        std::cout << "P1.getEuclideanPoint(): " << str(P1.getEuclideanPoint()) << "\n";
        log.add("getEuclideanPoint against x1", maxAbsDiff(P1.getEuclideanPoint(), x1));
        // A scaled point represents the same Euclidean point: the weight is divided out.
        const Point<double> P1_weighted(3.0 * P1);
        std::cout << "(3 P1).getEuclideanPoint(): " << str(P1_weighted.getEuclideanPoint()) << "\n";
        log.add("weighted point against x1", maxAbsDiff(P1_weighted.getEuclideanPoint(), x1));
        // Points are null vectors, and the inner product of two points is -0.5 times their squared distance.
        std::cout << "P1 | P1: " << (P1 | P1) << "\n";
        std::cout << "P1 | P2: " << (P1 | P2) << "\n";
        log.add("P1 | P1 = 0", std::abs((P1 | P1).evaluate().get<blades::scalar>()));
        log.add("-2 P1 | P2 against |x1 - x2|^2", std::abs(-2.0 * (P1 | P2).evaluate().get<blades::scalar>() - (x1 - x2).squaredNorm()));
        // A direction (free vector) is the outer product of a Euclidean vector with ei.
        const DirectionVector<double> direction(Eigen::Vector3d(0.0, 1.0, 2.0));
        const auto direction_definition = (Vector<double>(0.0, 1.0, 2.0) ^ ei).evaluate();
        std::cout << "v ^ ei: " << direction_definition << ",  DirectionVector(v): " << direction << "\n";
        log.add("v ^ ei against DirectionVector(v)", (direction_definition - direction).evaluate().maxAbsCoefficient());

        std::cout << "\n=== Point pair ===\n";
        const PointPair<double> PP_definition = P1 ^ P2;
        const PointPair<double> PP(P1, P2);
        std::cout << "P1 ^ P2:             " << PP_definition << "\n";
        std::cout << "PointPair(P1, P2):   " << PP << "\n";
        showSame("point pair", PP_definition, PP);
        const auto [Q1, Q2] = PP.getPoints();
        std::cout << "PP.getPoints(): " << str(Q1.getEuclideanPoint()) << " and " << str(Q2.getEuclideanPoint()) << "\n";
        std::cout << "PP.getCenter(): " << str(PP.getCenter()) << ",  PP.getRadius(): " << PP.getRadius() << "\n";
        log.add("getPoints against x1 and x2",
                std::max(maxAbsDiff(Q1.getEuclideanPoint(), x1), maxAbsDiff(Q2.getEuclideanPoint(), x2)));
        log.add("point pair getCenter against (x1 + x2) / 2", maxAbsDiff(PP.getCenter(), Eigen::Vector3d(0.5 * (x1 + x2))));
        log.add("point pair getRadius against |x1 - x2| / 2", std::abs(PP.getRadius() - 0.5 * (x1 - x2).norm()));

        std::cout << "\n=== Line ===\n";
        const Line<double> L_definition = P1 ^ P2 ^ ei;
        const Line<double> L(P1, P2);
        std::cout << "P1 ^ P2 ^ ei:   " << L_definition << "\n";
        std::cout << "Line(P1, P2):   " << L << "\n";
        showSame("line", L_definition, L);
        // The e0?i blades hold the direction and the e??i blades the moment (Pluecker coordinates).
        const Eigen::Vector3d d = (x2 - x1).normalized();
        std::cout << "L.getDirection(): " << str(L.getDirection()) << "\n";
        std::cout << "L.getMoment():    " << str(L.getMoment()) << "\n";
        std::cout << "L.getClosestPointToOrigin(): " << str(L.getClosestPointToOrigin()) << "\n";
        log.add("line getDirection against (x2 - x1) / |x2 - x1|", maxAbsDiff(L.getDirection(), d));
        log.add("line getMoment against x1 x d", maxAbsDiff(L.getMoment(), x1.cross(d)));
        log.add("line getMoment against x2 x d", maxAbsDiff(L.getMoment(), x2.cross(d)));
        log.add("line closest point against x1 - (x1.d) d", maxAbsDiff(L.getClosestPointToOrigin(), Eigen::Vector3d(x1 - x1.dot(d) * d)));

        std::cout << "\n=== Circle ===\n";
        const Circle<double> C_definition = P1 ^ P2 ^ P3;
        const Circle<double> C(P1, P2, P3);
        std::cout << "P1 ^ P2 ^ P3:          " << C_definition << "\n";
        std::cout << "Circle(P1, P2, P3):    " << C << "\n";
        showSame("circle", C_definition, C);
        // Closed form of the circumcentre: with a = x1 - x3, b = x2 - x3,
        //     c = x3 + ((|a|^2 b - |b|^2 a) x (a x b)) / (2 |a x b|^2).
        const Eigen::Vector3d ca = x1 - x3;
        const Eigen::Vector3d cb = x2 - x3;
        const Eigen::Vector3d circumcenter =
          x3 + (ca.squaredNorm() * cb - cb.squaredNorm() * ca).cross(ca.cross(cb)) / (2.0 * ca.cross(cb).squaredNorm());
        const double circumradius = (x1 - circumcenter).norm();
        const Eigen::Vector3d normal = (x2 - x1).cross(x3 - x1).normalized();
        std::cout << "C.getCenter(): " << str(C.getCenter()) << ",  C.getRadius(): " << C.getRadius() << "\n";
        const Plane<double> C_plane = C.getPlane();
        std::cout << "C.getPlane(): " << C_plane << "\n";
        std::cout << "  its normal " << str(C_plane.getNormal()) << " and distance " << C_plane.getDistance() << "\n";
        log.add("circle getCenter against the circumcentre", maxAbsDiff(C.getCenter(), circumcenter));
        log.add("circle getRadius against |x1 - c|", std::abs(C.getRadius() - circumradius));
        log.add("circle getPlane normal against (x2 - x1) x (x3 - x1)", maxAbsDiff(C_plane.getNormal(), normal));
        log.add("circle getPlane distance against n.x1", std::abs(C_plane.getDistance() - normal.dot(x1)));

        std::cout << "\n=== Plane ===\n";
        const Plane<double> E_definition = P1 ^ P2 ^ P3 ^ ei;
        const Plane<double> E(P1, P2, P3);
        std::cout << "P1 ^ P2 ^ P3 ^ ei:    " << E_definition << "\n";
        std::cout << "Plane(P1, P2, P3):    " << E << "\n";
        showSame("plane", E_definition, E);
        std::cout << "E.getNormal(): " << str(E.getNormal()) << ",  E.getDistance(): " << E.getDistance() << "\n";
        // The dual of a plane is a grade-1 element -w (n + delta ei), with no e0 component.
        std::cout << "E.getDual(): " << E.getDual() << "\n";
        log.add("plane getNormal against (x2 - x1) x (x3 - x1)", maxAbsDiff(E.getNormal(), normal));
        log.add("plane getDistance against n.x1", std::abs(E.getDistance() - normal.dot(x1)));
        // The same plane from its normal and distance: equal to P1 ^ P2 ^ P3 ^ ei up to a positive weight.
        const Plane<double> E_normal = Plane<double>::fromNormalAndDistance(normal, normal.dot(x1));
        std::cout << "Plane::fromNormalAndDistance(n, n.x1): " << E_normal << "\n";
        log.add("fromNormalAndDistance normal", maxAbsDiff(E_normal.getNormal(), normal));
        log.add("fromNormalAndDistance distance", std::abs(E_normal.getDistance() - normal.dot(x1)));
        log.add("fromNormalAndDistance = P1 ^ P2 ^ P3 ^ ei up to weight",
                maxAbsDiff(Eigen::Vector4d(E_normal.vector() / E_normal.norm()), Eigen::Vector4d(E.vector() / E.norm())));

        std::cout << "\n=== Sphere ===\n";
        // Four points on the sphere of centre c and radius r.
        const Eigen::Vector3d c(0.5, -1.0, 2.0);
        const double r = 1.5;
        const Eigen::Vector3d y1 = c + r * Eigen::Vector3d(1.0, 0.2, -0.3).normalized();
        const Eigen::Vector3d y2 = c + r * Eigen::Vector3d(-0.5, 1.0, 0.4).normalized();
        const Eigen::Vector3d y3 = c + r * Eigen::Vector3d(0.1, -0.7, 1.0).normalized();
        const Eigen::Vector3d y4 = c + r * Eigen::Vector3d(-0.6, -0.6, -1.0).normalized();
        const Point<double> S1(y1), S2(y2), S3(y3), S4(y4);
        const Sphere<double> S_definition = S1 ^ S2 ^ S3 ^ S4;
        const Sphere<double> S(S1, S2, S3, S4);
        std::cout << "S1 ^ S2 ^ S3 ^ S4:           " << S_definition << "\n";
        std::cout << "Sphere(S1, S2, S3, S4):      " << S << "\n";
        showSame("sphere", S_definition, S);
        std::cout << "S.getCenter(): " << str(S.getCenter()) << ",  S.getRadius(): " << S.getRadius() << "\n";
        log.add("sphere getCenter against c", maxAbsDiff(S.getCenter(), c));
        log.add("sphere getRadius against r", std::abs(S.getRadius() - r));
        // The dual sphere is w (C - 0.5 r^2 ei): the centre point shifted along ei by the radius.
        const Point<double> S_dual = S.getDual();
        std::cout << "S.getDual(): " << S_dual << "\n";
        Eigen::Matrix<double, 5, 1> dual_closed_form;
        dual_closed_form << 1.0, c, 0.5 * (c.squaredNorm() - r * r);
        log.add("dual sphere / weight against C - 0.5 r^2 ei", maxAbsDiff(Eigen::Matrix<double, 5, 1>(S_dual.vector() / S_dual.weight()), dual_closed_form));
        // The constructor from centre and radius gives the same sphere up to weight and orientation.
        const Sphere<double> S_center(Point<double>(c), r);
        std::cout << "Sphere(Point(c), r): " << S_center << "\n";
        std::cout << "  its centre " << str(S_center.getCenter()) << " and radius " << S_center.getRadius() << "\n";
        log.add("Sphere(c, r) getCenter", maxAbsDiff(S_center.getCenter(), c));
        log.add("Sphere(c, r) getRadius", std::abs(S_center.getRadius() - r));
        const Eigen::Matrix<double, 5, 1> u = S.vector() / S.norm();
        const Eigen::Matrix<double, 5, 1> v = S_center.vector() / S_center.norm();
        log.add("Sphere(c, r) = S1 ^ S2 ^ S3 ^ S4 up to weight", std::min(maxAbsDiff(u, v), maxAbsDiff(u, Eigen::Matrix<double, 5, 1>(-v))));
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    std::cout << "check geometric_primitives: max error " << log.max_error << std::endl;
    return log.max_error < 1e-9 ? 0 : 1;
}
