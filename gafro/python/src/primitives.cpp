// The vectors and geometric primitives: points, point pairs, lines, circles, planes and spheres.
#include "bindings.hpp"
#include "multivector_class.hpp"

namespace gafro_python
{
    namespace
    {
        using Vector = gafro::Vector<double>;
        using DirectionVector = gafro::DirectionVector<double>;
        using TangentVector = gafro::TangentVector<double>;
        using Point = gafro::Point<double>;
        using PointPair = gafro::PointPair<double>;
        using Line = gafro::Line<double>;
        using Circle = gafro::Circle<double>;
        using Plane = gafro::Plane<double>;
        using Sphere = gafro::Sphere<double>;

        /// The readable forms fall back to the coefficients where the primitive is degenerate.
        template <class X, class F>
        std::string describedOr(const X &x, const char *name, F describe_primitive)
        {
            try
            {
                return std::string(name) + "(" + describe_primitive(x) + ")";
            }
            catch (const std::exception &)
            {
                return defaultRepresentation(x, name);
            }
        }

        template <class X>
        std::string euclideanRepresentation(const X &x, const char *name)
        {
            return std::string(name) + tuple(x.toEigen());
        }

        std::string pointRepresentation(const Point &p)
        {
            // Point(x, y, z) when it is the unit-weight conformal point of x; a multiple, or a dual sphere, shows its coefficients.
            if (p.weight() == 1.0)
            {
                const Eigen::Vector3d x = p.getEuclideanPoint();
                const Point unit(x);
                if ((unit.vector() - p.vector()).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, p.maxAbsCoefficient()))
                {
                    return "Point" + tuple(x);
                }
            }
            return defaultRepresentation(p, "Point");
        }

        std::string radiusText(double squared_radius)
        {
            return squared_radius >= 0 ? "radius " + number(std::sqrt(squared_radius)) : "squared radius " + number(squared_radius);
        }

        template <class X>
        auto fromPoints(py::handle value, const char *name)
        {
            return constructFrom<X>(value, name, [name](py::handle v) -> X {
                throw py::type_error(std::string(name) + ": expected a multivector with the blades of a " + name + ", got " + describe(v));
            });
        }

        template <class X>
        void defineEuclideanVector(py::module_ &m, const char *name, const char *doc)
        {
            static const std::string type_name = name;
            auto cls = defineMultivectorClass<X>(m, name, doc, [](const X &x) { return euclideanRepresentation(x, type_name.c_str()); });
            cls.def(py::init<>(), "Zero.");
            cls.def(py::init([](py::object x, py::object y, py::object z) { return X(toScalar(x, "x"), toScalar(y, "y"), toScalar(z, "z")); }),
                    py::arg("x"), py::arg("y"), py::arg("z"), "From the three coefficients x, y, z (numbers).");
            cls.def(py::init([](py::object value) {
                        return constructFrom<X>(value, type_name.c_str(), [](py::handle v) { return X(toEigen<3>(v, "vector")); });
                    }),
                    py::arg("vector"), "From a 3-vector (x, y, z), shape (3,), or from a multivector with these blades.");
            cls.def(
              "toEigen", [](const X &x) { return numpyOrder(x.toEigen()); }, "The 3-vector (x, y, z), shape (3,).");
        }

        /// The Euclidean vectors: Vector, DirectionVector, TangentVector.
        void bindVectors(py::module_ &m)
        {
            defineEuclideanVector<Vector>(m, "Vector", "A Euclidean vector x e1 + y e2 + z e3.");
            defineEuclideanVector<DirectionVector>(m, "DirectionVector",
                                                   "A direction (free vector) x ^ ei = x e1i + y e2i + z e3i: a vector with no position, invariant "
                                                   "under translation.");
            defineEuclideanVector<TangentVector>(m, "TangentVector", "A tangent vector at the origin e0 ^ x = x e01 + y e02 + z e03.");
        }

        /// Point: the conformal point of a Euclidean position.
        void bindPoint(py::module_ &m)
        {
            auto point = defineMultivectorClass<Point>(
              m, "Point",
              "The conformal point P = e0 + x + 0.5 |x|^2 ei of the Euclidean position x (metres). A multiple "
              "w P has weight w (its e0 coefficient) and is the same point. The type stores any grade-1 "
              "element (dual spheres and planes have the same blades).",
              &pointRepresentation);
            point.def(py::init<>(), "The origin e0.");
            point.def(py::init([](py::object x, py::object y, py::object z) { return Point(toScalar(x, "x"), toScalar(y, "y"), toScalar(z, "z")); }),
                      py::arg("x"), py::arg("y"), py::arg("z"), "The unit-weight point of the position (x, y, z) (numbers, metres).");
            point.def(py::init([](py::object value) {
                          return constructFrom<Point>(value, "Point", [](py::handle v) { return Point(toEigen<3>(v, "position")); });
                      }),
                      py::arg("position"), "From a Euclidean position, shape (3,) (metres), or from a grade-1 multivector.");
            point.def("weight", &Point::weight, "The e0 coefficient.");
            point.def(
              "getEuclideanPoint", [](const Point &p) { return numpyOrder(p.getEuclideanPoint()); },
              "The Euclidean position (e1, e2, e3) / weight, shape (3,); ValueError for a point at infinity.");
            point.def("withUnitWeight", &Point::withUnitWeight, "The point divided by its weight; ValueError for a point at infinity.");
            point.def("euclideanScale", &Point::euclideanScale,
                      "The largest of |e0|, |e1|, |e2|, |e3|: the weight is degenerate when small against it (a flat or infinite point).");
        }

        /// PointPair: the 0-sphere P1 ^ P2.
        void bindPointPair(py::module_ &m)
        {
            auto pair = defineMultivectorClass<PointPair>(m, "PointPair",
                                                          "The point pair P1 ^ P2: a 0-sphere, the intersection of a line and a sphere; real when "
                                                          "PP^2 > 0, imaginary when PP^2 < 0.",
                                                          [](const PointPair &x) {
                                                              return describedOr(x, "PointPair", [](const PointPair &pp) {
                                                                  const auto [a, b] = pp.getPoints();
                                                                  return tuple(a.getEuclideanPoint()) + ", " + tuple(b.getEuclideanPoint());
                                                              });
                                                          });
            pair.def(py::init<>(), "Zero.");
            pair.def(py::init<const Point &, const Point &>(), py::arg("p1"), py::arg("p2"), "P1 ^ P2 of two Points.");
            pair.def(py::init([](py::object value) { return fromPoints<PointPair>(value, "PointPair"); }), py::arg("multivector"),
                     "From a multivector with the blades of a point pair (TypeError for other values).");
            pair.def(
              "getPoints", [](const PointPair &pp) { return py::make_tuple(pp.getPoints().first, pp.getPoints().second); },
              "The two points, each of unit weight (for P1 ^ P2 the first is P1); ValueError when degenerate or imaginary.");
            pair.def(
              "getCenter", [](const PointPair &pp) { return numpyOrder(pp.getCenter()); }, "The midpoint of the two points, shape (3,).");
            pair.def("getSquaredRadius", &PointPair::getSquaredRadius,
                     "PP^2 / (ei _| PP)^2: half the distance of the points squared; negative for an imaginary pair.");
            pair.def("getRadius", &PointPair::getRadius, "Half the distance of the points (metres); ValueError for an imaginary pair.");
        }

        /// Line: the line P1 ^ P2 ^ ei.
        void bindLine(py::module_ &m)
        {
            auto line = defineMultivectorClass<Line>(m, "Line",
                                                     "The line P1 ^ P2 ^ ei through two points: the e0?i blades hold the direction, the e??i blades "
                                                     "the moment.",
                                                     [](const Line &x) {
                                                         return describedOr(x, "Line", [](const Line &l) {
                                                             return "through " + tuple(l.getClosestPointToOrigin()) + ", direction " +
                                                                    tuple(l.getDirection());
                                                         });
                                                     });
            line.def(py::init<>(), "Zero.");
            line.def(py::init<const Point &, const Point &>(), py::arg("p1"), py::arg("p2"),
                     "The line P1 ^ P2 ^ ei through two Points, from p1 towards p2.");
            line.def(py::init([](py::object value) { return fromPoints<Line>(value, "Line"); }), py::arg("multivector"),
                     "From a multivector with the blades of a line (TypeError for other values).");
            line.def_static(
              "fromPointAndDirection",
              [](py::object point, py::object direction) {
                  return Line::fromPointAndDirection(toEigen<3>(point, "point"), toEigen<3>(direction, "direction"));
              },
              py::arg("point"), py::arg("direction"),
              "The unit-weight line through a point along a direction (normalised; not zero). point, direction: shape (3,).");
            line.def(
              "getDirection", [](const Line &l) { return numpyOrder(l.getDirection()); },
              "The unit direction from the first point towards the second, shape (3,); ValueError when degenerate.");
            line.def(
              "getMoment", [](const Line &l) { return numpyOrder(l.getMoment()); },
              "The moment a x d of the unit-direction line for any point a on it (Pluecker coordinates), shape (3,).");
            line.def(
              "getClosestPointToOrigin", [](const Line &l) { return numpyOrder(l.getClosestPointToOrigin()); },
              "The point of the line closest to the origin, d x m, shape (3,).");
        }

        /// Circle: the circle P1 ^ P2 ^ P3.
        void bindCircle(py::module_ &m)
        {
            auto circle = defineMultivectorClass<Circle>(m, "Circle",
                                                         "The circle P1 ^ P2 ^ P3 through three points: centre C ei C (up to weight), carrier plane "
                                                         "C ^ ei, squared radius -C^2 / (ei _| C)^2.",
                                                         [](const Circle &x) {
                                                             return describedOr(x, "Circle", [](const Circle &c) {
                                                                 return "center " + tuple(c.getCenter()) + ", normal " + tuple(c.getNormal()) + ", " +
                                                                        radiusText(c.getSquaredRadius());
                                                             });
                                                         });
            circle.def(py::init<>(), "Zero.");
            circle.def(py::init<const Point &, const Point &, const Point &>(), py::arg("p1"), py::arg("p2"), py::arg("p3"),
                       "The circle P1 ^ P2 ^ P3 through three Points.");
            circle.def(py::init([](py::object value) { return fromPoints<Circle>(value, "Circle"); }), py::arg("multivector"),
                       "From a multivector with the blades of a circle (TypeError for other values).");
            circle.def_static(
              "fromCenterNormalAndSquaredRadius",
              [](py::object center, py::object normal, py::object squared_radius) {
                  return Circle::fromCenterNormalAndSquaredRadius(toEigen<3>(center, "center"), toEigen<3>(normal, "normal"),
                                                                  toScalar(squared_radius, "squared_radius"));
              },
              py::arg("center"), py::arg("normal"), py::arg("squared_radius"),
              "The circle of centre `center` (shape (3,)) in the plane through it with the normal `normal` (shape (3,), normalised; not "
              "zero), oriented by the right-hand rule about the normal, of squared radius `squared_radius` (negative: an imaginary circle).");
            circle.def(
              "getCenter", [](const Circle &c) { return numpyOrder(c.getCenter()); },
              "The centre, shape (3,); ValueError for a flat circle (collinear points).");
            circle.def("getSquaredRadius", &Circle::getSquaredRadius, "The signed squared radius (negative for an imaginary circle).");
            circle.def("getRadius", &Circle::getRadius, "The radius (metres); ValueError for a flat or imaginary circle.");
            circle.def("getPlane", &Circle::getPlane, "The carrier plane C ^ ei.");
            circle.def(
              "getNormal", [](const Circle &c) { return numpyOrder(c.getNormal()); },
              "The unit normal of the circle's plane, its orientation, shape (3,): Circle(p1, p2, p3) has the normal of (p2 - p1) x (p3 - p1).");
        }

        /// Plane: the plane P1 ^ P2 ^ P3 ^ ei.
        void bindPlane(py::module_ &m)
        {
            auto plane = defineMultivectorClass<Plane>(m, "Plane",
                                                       "The plane P1 ^ P2 ^ P3 ^ ei through three points: the plane {x : n.x = delta} of the unit "
                                                       "normal n along (x2 - x1) x (x3 - x1) and the distance delta from the origin.",
                                                       [](const Plane &x) {
                                                           return describedOr(x, "Plane", [](const Plane &p) {
                                                               return "normal " + tuple(p.getNormal()) + ", distance " + number(p.getDistance());
                                                           });
                                                       });
            plane.def(py::init<>(), "Zero.");
            plane.def(py::init<const Point &, const Point &, const Point &>(), py::arg("p1"), py::arg("p2"), py::arg("p3"),
                      "The plane P1 ^ P2 ^ P3 ^ ei through three Points.");
            plane.def(py::init([](py::object value) { return fromPoints<Plane>(value, "Plane"); }), py::arg("multivector"),
                      "From a multivector with the blades of a plane (TypeError for other values).");
            plane.def_static(
              "fromNormalAndDistance",
              [](py::object normal, py::object distance) {
                  return Plane::fromNormalAndDistance(toEigen<3>(normal, "normal"), toScalar(distance, "distance"));
              },
              py::arg("normal"), py::arg("distance"), "The plane {x : n.x = distance} for a unit normal n (shape (3,)) and a distance (metres).");
            plane.def("getDual", &Plane::getDual, "The dual E* = -w (n + delta ei), a grade-1 element with the blades of a Point.");
            plane.def(
              "getNormal", [](const Plane &p) { return numpyOrder(p.getNormal()); },
              "The unit normal, along (x2 - x1) x (x3 - x1) for the plane through x1, x2, x3, shape (3,); ValueError when degenerate.");
            plane.def("getDistance", &Plane::getDistance, "The signed distance from the origin along the normal (metres).");
        }

        /// Sphere: the sphere P1 ^ P2 ^ P3 ^ P4.
        void bindSphere(py::module_ &m)
        {
            auto sphere = defineMultivectorClass<Sphere>(
              m, "Sphere",
              "The sphere P1 ^ P2 ^ P3 ^ P4 through four points; its dual is proportional to C - 0.5 r^2 ei "
              "for the centre C and the radius r.",
              [](const Sphere &x) {
                  return describedOr(x, "Sphere",
                                     [](const Sphere &s) { return "center " + tuple(s.getCenter()) + ", " + radiusText(s.getSquaredRadius()); });
              });
            sphere.def(py::init<>(), "Zero.");
            sphere.def(py::init<const Point &, const Point &, const Point &, const Point &>(), py::arg("p1"), py::arg("p2"), py::arg("p3"),
                       py::arg("p4"), "The sphere P1 ^ P2 ^ P3 ^ P4 through four Points.");
            sphere.def(py::init([](const Point &center, py::object radius) { return Sphere(center, toScalar(radius, "radius")); }), py::arg("center"),
                       py::arg("radius"), "The sphere (C - 0.5 r^2 ei) I of a centre (a Point) and a radius r (a number, metres).");
            sphere.def(py::init([](py::object value) { return fromPoints<Sphere>(value, "Sphere"); }), py::arg("multivector"),
                       "From a multivector with the blades of a sphere (TypeError for other values).");
            sphere.def_static(
              "fromCenterAndSquaredRadius",
              [](py::object center, py::object squared_radius) {
                  return Sphere::fromCenterAndSquaredRadius(toEigen<3>(center, "center"), toScalar(squared_radius, "squared_radius"));
              },
              py::arg("center"), py::arg("squared_radius"),
              "The sphere of a centre (shape (3,)) and a squared radius; negative: an imaginary sphere, which Sphere(center, radius) cannot "
              "express.");
            sphere.def("getDual", &Sphere::getDual, "The dual sphere S*, a grade-1 element (the blades of a Point).");
            sphere.def(
              "getCenter", [](const Sphere &s) { return numpyOrder(s.getCenter()); },
              "The centre, shape (3,); ValueError for a flat sphere (coplanar points).");
            sphere.def("getSquaredRadius", &Sphere::getSquaredRadius, "The signed squared radius (negative for an imaginary sphere).");
            sphere.def("getRadius", &Sphere::getRadius, "The radius (metres); ValueError for a flat or imaginary sphere.");
        }
    }  // namespace

    void bindPrimitives(py::module_ &m)
    {
        bindVectors(m);
        bindPoint(m);
        bindPointPair(m);
        bindLine(m);
        bindCircle(m);
        bindPlane(m);
        bindSphere(m);
    }

}  // namespace gafro_python
