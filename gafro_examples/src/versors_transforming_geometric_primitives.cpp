// Tutorial 5: versors transforming geometric primitives.
//
// A versor V acts on any multivector X by the sandwich product X' = V X ~V. Because the sandwich is an
// outermorphism, V (A ^ B) ~V = (V A ~V) ^ (V B ~V), one formula transforms every primitive:
// transforming a line P1 ^ P2 ^ ei is the same as transforming its points (and ei, which rotations and
// translations leave fixed). gafro's versors provide this as V.apply(X), which returns X's own type:
// a rotated Point is a Point, a translated Circle is a Circle.
//
// This program applies a Rotor, a Translator, a Motor and a Dilator to points, lines, circles, planes
// and spheres, and compares each result with the primitive built from the points moved by the
// corresponding Euclidean map computed with Eigen (for the motor, Eigen::Isometry3d).

#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <functional>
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

    using Map = std::function<Eigen::Vector3d(const Eigen::Vector3d &)>;

    /// The primitives used throughout, given by their Euclidean points.
    struct Scene
    {
        Eigen::Vector3d x1{ 1.0, 0.5, -0.2 };
        Eigen::Vector3d x2{ -0.4, 2.0, 0.3 };
        Eigen::Vector3d x3{ 0.7, -1.0, 1.1 };
        Eigen::Vector3d c{ 0.5, -1.0, 2.0 };
        double r = 1.5;

        Point<double> point() const { return Point<double>(x1); }
        Line<double> line() const { return Line<double>(Point<double>(x1), Point<double>(x2)); }
        Circle<double> circle() const { return Circle<double>(Point<double>(x1), Point<double>(x2), Point<double>(x3)); }
        Plane<double> plane() const { return Plane<double>(Point<double>(x1), Point<double>(x2), Point<double>(x3)); }
        Sphere<double> sphere() const { return Sphere<double>(Point<double>(c), r); }
    };

    /// Applies a rigid versor (rotor, translator or motor) to every primitive of the scene and compares
    /// with the primitives through the points moved by the Euclidean map f. For rigid motions ei is
    /// invariant and points keep weight one, so the results are equal coefficient by coefficient.
    template <class V>
    void transformScene(const std::string &name, const V &versor, const Map &f, const Scene &scene, ErrorLog &log)
    {
        const Point<double> P = versor.apply(scene.point());
        std::cout << name << " applied to the point " << str(scene.x1) << ": " << P << " = " << str(P.getEuclideanPoint()) << "\n";
        log.add(name + " point against Eigen", maxAbsDiff(P.getEuclideanPoint(), f(scene.x1)));
        log.add(name + " point keeps weight one", std::abs(P.weight() - 1.0));
        log.add(name + " point stays null (P.P = 0)", std::abs((P | P).evaluate().template get<blades::scalar>()));

        const Line<double> L = versor.apply(scene.line());
        const Line<double> L_expected(Point<double>(f(scene.x1)), Point<double>(f(scene.x2)));
        std::cout << name << " applied to the line: " << L << "\n";
        log.add(name + " line against the line through the moved points", (L - L_expected).evaluate().maxAbsCoefficient());

        const Circle<double> C = versor.apply(scene.circle());
        const Circle<double> C_expected(Point<double>(f(scene.x1)), Point<double>(f(scene.x2)), Point<double>(f(scene.x3)));
        std::cout << name << " applied to the circle: centre " << str(C.getCenter()) << ", radius " << C.getRadius() << "\n";
        log.add(name + " circle against the circle through the moved points", (C - C_expected).evaluate().maxAbsCoefficient());
        log.add(name + " circle radius is preserved", std::abs(C.getRadius() - scene.circle().getRadius()));

        const Plane<double> E = versor.apply(scene.plane());
        const Plane<double> E_expected(Point<double>(f(scene.x1)), Point<double>(f(scene.x2)), Point<double>(f(scene.x3)));
        std::cout << name << " applied to the plane: normal " << str(E.getNormal()) << ", distance " << E.getDistance() << "\n";
        log.add(name + " plane against the plane through the moved points", (E - E_expected).evaluate().maxAbsCoefficient());
        // The normal transforms like a direction: f(x + n) - f(x).
        log.add(name + " plane normal against the moved normal",
                maxAbsDiff(E.getNormal(), Eigen::Vector3d(f(scene.x1 + scene.plane().getNormal()) - f(scene.x1))));

        const Sphere<double> S = versor.apply(scene.sphere());
        std::cout << name << " applied to the sphere: centre " << str(S.getCenter()) << ", radius " << S.getRadius() << "\n";
        log.add(name + " sphere centre against Eigen", maxAbsDiff(S.getCenter(), f(scene.c)));
        log.add(name + " sphere radius is preserved", std::abs(S.getRadius() - scene.r));
        log.add(name + " sphere against Sphere(moved centre, r)",
                (S - Sphere<double>(Point<double>(f(scene.c)), scene.r)).evaluate().maxAbsCoefficient());
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        const Scene scene;
        std::cout << "point P: " << scene.point() << "\n";
        std::cout << "line L: " << scene.line() << "\n";
        std::cout << "circle C: " << scene.circle() << "\n";
        std::cout << "plane E: " << scene.plane() << "\n";
        std::cout << "sphere S: " << scene.sphere() << "\n";

        // The rotation by theta about the unit axis n, and the translation t.
        const Eigen::Vector3d n = Eigen::Vector3d(0.3, -1.0, 0.8).normalized();
        const double theta = 0.9;
        const Eigen::Matrix3d rotation = Eigen::AngleAxisd(theta, n).toRotationMatrix();
        const Eigen::Vector3d t(1.0, -0.5, 2.0);

        std::cout << "\n=== Rotor ===\n";
        // R = cos(theta / 2) - sin(theta / 2) B rotates about the axis n through the origin.
        const Rotor<double> R = Rotor<double>::fromAxisAngle(n, theta);
        std::cout << "R: " << R << "\n";
        log.add("rotor matrix against Eigen::AngleAxisd", maxAbsDiff(R.toRotationMatrix(), rotation));
        transformScene("rotor", R, [&](const Eigen::Vector3d &x) -> Eigen::Vector3d { return rotation * x; }, scene, log);
        // A direction vector v ^ ei is rotated like a vector.
        const DirectionVector<double> v(0.2, 1.0, -0.7);
        const DirectionVector<double> v_rotated = R.apply(v);
        std::cout << "rotor applied to the direction " << v << ": " << v_rotated << "\n";
        log.add("rotated direction against Eigen", maxAbsDiff(v_rotated.toEigen(), Eigen::Vector3d(rotation * v.toEigen())));

        std::cout << "\n=== Translator ===\n";
        // T = 1 - 0.5 t ei moves everything by t.
        const Translator<double> T(t);
        std::cout << "T: " << T << "\n";
        transformScene("translator", T, [&](const Eigen::Vector3d &x) -> Eigen::Vector3d { return x + t; }, scene, log);
        // Directions have no position: translations leave them unchanged.
        const DirectionVector<double> v_translated = T.apply(v);
        std::cout << "translator applied to the direction " << v << ": " << v_translated << "\n";
        log.add("translated direction is unchanged", maxAbsDiff(v_translated.toEigen(), v.toEigen()));

        std::cout << "\n=== Motor ===\n";
        // M = T R rotates, then translates. toIsometry() gives the same motion as an Eigen transform.
        const Motor<double> M(T, R);
        std::cout << "M: " << M << "\n";
        Eigen::Isometry3d expected_isometry = Eigen::Isometry3d::Identity();
        expected_isometry.translate(t);
        expected_isometry.rotate(Eigen::AngleAxisd(theta, n));
        const Eigen::Isometry3d isometry = M.toIsometry();
        std::cout << "M.toIsometry():\n" << isometry.matrix() << "\n";
        log.add("motor isometry against Eigen translate * rotate", maxAbsDiff(isometry.matrix(), expected_isometry.matrix()));
        transformScene("motor", M, [&](const Eigen::Vector3d &x) -> Eigen::Vector3d { return expected_isometry * x; }, scene, log);
        // Motor::apply takes a closed form for points; it agrees with the general sandwich M P ~M.
        const Point<double> P_sandwich(selectBlades<Point<double>::blade_mask>(sandwich(M, scene.point())));
        log.add("motor point closed form against the sandwich M P ~M", (M.apply(scene.point()) - P_sandwich).evaluate().maxAbsCoefficient());
        // Composition is the geometric product: (M2 M1) X = M2 (M1 X), like the product of isometries.
        Eigen::Isometry3d second = Eigen::Isometry3d::Identity();
        second.translate(Eigen::Vector3d(-0.3, 0.8, 0.1));
        second.rotate(Eigen::AngleAxisd(-1.4, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
        const Motor<double> M2(second);
        const Motor<double> M21 = M2 * M;
        const Eigen::Vector3d composed = M21.apply(scene.point()).getEuclideanPoint();
        std::cout << "(M2 M) applied to the point: " << str(composed) << "\n";
        log.add("composed motor against the product of Eigen isometries", maxAbsDiff(composed, Eigen::Vector3d(second * expected_isometry * scene.x1)));
        log.add("composed motor isometry against Eigen", maxAbsDiff(M21.toIsometry().matrix(), (second * expected_isometry).matrix()));
        // The inverse motion ~M undoes M.
        const Eigen::Vector3d back = M.inverse().apply(M.apply(scene.point())).getEuclideanPoint();
        log.add("~M undoes M", maxAbsDiff(back, scene.x1));

        std::cout << "\n=== Dilator ===\n";
        // D scales space by s about the origin. It is not a rigid motion: D e0 ~D = e0 / s and
        // D ei ~D = s ei, so a point of weight one comes back with weight 1 / s, and an outer product of
        // k points (and m factors ei) with weight s^(m - k). The primitive is the same up to that weight.
        const double s = 2.0;
        const Dilator<double> D(s);
        const auto scaled = [&](const Eigen::Vector3d &x) -> Eigen::Vector3d { return s * x; };
        std::cout << "D: " << D << "\n";
        const Point<double> P_scaled = D.apply(scene.point());
        std::cout << "dilator applied to the point: " << P_scaled << " = " << str(P_scaled.getEuclideanPoint()) << "\n";
        log.add("dilated point against s x", maxAbsDiff(P_scaled.getEuclideanPoint(), scaled(scene.x1)));
        log.add("dilated point has weight 1 / s", std::abs(P_scaled.weight() - 1.0 / s));
        const Line<double> L_scaled = D.apply(scene.line());
        const Line<double> L_scaled_expected(Point<double>(scaled(scene.x1)), Point<double>(scaled(scene.x2)));
        std::cout << "dilator applied to the line: direction " << str(L_scaled.getDirection()) << ", moment " << str(L_scaled.getMoment()) << "\n";
        log.add("dilated line times s against the line through the scaled points", (s * L_scaled - L_scaled_expected).evaluate().maxAbsCoefficient());
        log.add("dilated line moment is scaled by s", maxAbsDiff(L_scaled.getMoment(), Eigen::Vector3d(s * scene.line().getMoment())));
        const Circle<double> C_scaled = D.apply(scene.circle());
        const Circle<double> C_scaled_expected(Point<double>(scaled(scene.x1)), Point<double>(scaled(scene.x2)), Point<double>(scaled(scene.x3)));
        std::cout << "dilator applied to the circle: centre " << str(C_scaled.getCenter()) << ", radius " << C_scaled.getRadius() << "\n";
        log.add("dilated circle times s^3 against the circle through the scaled points",
                (s * s * s * C_scaled - C_scaled_expected).evaluate().maxAbsCoefficient());
        log.add("dilated circle radius is scaled by s", std::abs(C_scaled.getRadius() - s * scene.circle().getRadius()));
        const Plane<double> E_scaled = D.apply(scene.plane());
        const Plane<double> E_scaled_expected(Point<double>(scaled(scene.x1)), Point<double>(scaled(scene.x2)), Point<double>(scaled(scene.x3)));
        std::cout << "dilator applied to the plane: normal " << str(E_scaled.getNormal()) << ", distance " << E_scaled.getDistance() << "\n";
        log.add("dilated plane times s^2 against the plane through the scaled points", (s * s * E_scaled - E_scaled_expected).evaluate().maxAbsCoefficient());
        log.add("dilated plane distance is scaled by s", std::abs(E_scaled.getDistance() - s * scene.plane().getDistance()));
        const Sphere<double> S_scaled = D.apply(scene.sphere());
        std::cout << "dilator applied to the sphere: centre " << str(S_scaled.getCenter()) << ", radius " << S_scaled.getRadius() << "\n";
        log.add("dilated sphere centre against s c", maxAbsDiff(S_scaled.getCenter(), scaled(scene.c)));
        log.add("dilated sphere radius against s r", std::abs(S_scaled.getRadius() - s * scene.r));
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    std::cout << "check versors_transforming_geometric_primitives: max error " << log.max_error << std::endl;
    return log.max_error < 1e-9 ? 0 : 1;
}
