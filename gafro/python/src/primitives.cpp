// The vectors and geometric primitives (points, point pairs, lines, circles, planes, spheres) and the incidence
// functions (intersections, reflections, projections, distances).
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
            cls.def(py::init<>());
            cls.def(py::init([](py::handle x, py::handle y, py::handle z) { return X(toScalar(x, "x"), toScalar(y, "y"), toScalar(z, "z")); }),
                    py::arg("x"), py::arg("y"), py::arg("z"));
            cls.def(py::init([](py::handle value) {
                        return constructFrom<X>(value, type_name.c_str(), [](py::handle v) { return X(toEigen<3>(v, "vector")); });
                    }),
                    py::arg("vector"), "From a 3-vector, or from a multivector with these blades.");
            cls.def(
              "toEigen", [](const X &x) { return toNumpy(x.toEigen()); }, "The 3-vector.");
        }
    }  // namespace

    void bindPrimitives(py::module_ &m)
    {
        defineEuclideanVector<Vector>(m, "Vector", "A Euclidean vector x e1 + y e2 + z e3.");
        defineEuclideanVector<DirectionVector>(m, "DirectionVector", "A direction (free vector) x e1i + y e2i + z e3i.");
        defineEuclideanVector<TangentVector>(m, "TangentVector", "A tangent vector at the origin x e01 + y e02 + z e03.");

        auto point = defineMultivectorClass<Point>(m, "Point", "The conformal point P = e0 + x + 0.5 |x|^2 ei.", &pointRepresentation);
        point.def(py::init<>(), "The origin e0.");
        point.def(py::init([](py::handle x, py::handle y, py::handle z) { return Point(toScalar(x, "x"), toScalar(y, "y"), toScalar(z, "z")); }),
                  py::arg("x"), py::arg("y"), py::arg("z"));
        point.def(py::init([](py::handle value) {
                      return constructFrom<Point>(value, "Point", [](py::handle v) { return Point(toEigen<3>(v, "position")); });
                  }),
                  py::arg("position"), "From a Euclidean position (3-vector), or from a grade-1 multivector.");
        point.def("weight", &Point::weight, "The e0 coefficient.");
        point.def(
          "getEuclideanPoint", [](const Point &p) { return toNumpy(p.getEuclideanPoint()); },
          "The Euclidean position (e1, e2, e3) / weight; ValueError for a point at infinity.");
        point.def("withUnitWeight", &Point::withUnitWeight, "The point divided by its weight.");
        point.def("euclideanScale", &Point::euclideanScale);

        auto pair = defineMultivectorClass<PointPair>(m, "PointPair", "The point pair P1 ^ P2.", [](const PointPair &x) {
            return describedOr(x, "PointPair", [](const PointPair &pp) {
                const auto [a, b] = pp.getPoints();
                return tuple(a.getEuclideanPoint()) + ", " + tuple(b.getEuclideanPoint());
            });
        });
        pair.def(py::init<>());
        pair.def(py::init<const Point &, const Point &>(), py::arg("p1"), py::arg("p2"));
        pair.def(py::init([](py::handle value) { return fromPoints<PointPair>(value, "PointPair"); }), py::arg("multivector"));
        pair.def(
          "getPoints", [](const PointPair &pp) { return py::make_tuple(pp.getPoints().first, pp.getPoints().second); },
          "The two points, each of unit weight (for P1 ^ P2 the first is P1); ValueError when degenerate or imaginary.");
        pair.def(
          "getCenter", [](const PointPair &pp) { return toNumpy(pp.getCenter()); }, "The midpoint.");
        pair.def("getSquaredRadius", &PointPair::getSquaredRadius, "Signed: negative for an imaginary pair.");
        pair.def("getRadius", &PointPair::getRadius, "Half the distance of the points; ValueError for an imaginary pair.");

        auto line = defineMultivectorClass<Line>(m, "Line", "The line P1 ^ P2 ^ ei.", [](const Line &x) {
            return describedOr(x, "Line", [](const Line &l) {
                return "through " + tuple(l.getClosestPointToOrigin()) + ", direction " + tuple(l.getDirection());
            });
        });
        line.def(py::init<>());
        line.def(py::init<const Point &, const Point &>(), py::arg("p1"), py::arg("p2"));
        line.def(py::init([](py::handle value) { return fromPoints<Line>(value, "Line"); }), py::arg("multivector"));
        line.def_static(
          "fromPointAndDirection",
          [](py::handle point, py::handle direction) { return Line::fromPointAndDirection(toEigen<3>(point, "point"), toEigen<3>(direction, "direction")); },
          py::arg("point"), py::arg("direction"), "The unit-weight line through a point along a (non-zero) direction.");
        line.def(
          "getDirection", [](const Line &l) { return toNumpy(l.getDirection()); }, "Unit direction; ValueError when degenerate.");
        line.def(
          "getMoment", [](const Line &l) { return toNumpy(l.getMoment()); }, "a x d for any point a on the line.");
        line.def(
          "getClosestPointToOrigin", [](const Line &l) { return toNumpy(l.getClosestPointToOrigin()); });

        auto circle = defineMultivectorClass<Circle>(m, "Circle", "The circle P1 ^ P2 ^ P3.", [](const Circle &x) {
            return describedOr(x, "Circle", [](const Circle &c) {
                return "center " + tuple(c.getCenter()) + ", normal " + tuple(c.getNormal()) + ", " + radiusText(c.getSquaredRadius());
            });
        });
        circle.def(py::init<>());
        circle.def(py::init<const Point &, const Point &, const Point &>(), py::arg("p1"), py::arg("p2"), py::arg("p3"));
        circle.def(py::init([](py::handle value) { return fromPoints<Circle>(value, "Circle"); }), py::arg("multivector"));
        circle.def_static(
          "fromCenterNormalAndSquaredRadius",
          [](py::handle center, py::handle normal, py::handle squared_radius) {
              return Circle::fromCenterNormalAndSquaredRadius(toEigen<3>(center, "center"), toEigen<3>(normal, "normal"),
                                                              toScalar(squared_radius, "squared_radius"));
          },
          py::arg("center"), py::arg("normal"), py::arg("squared_radius"));
        circle.def(
          "getCenter", [](const Circle &c) { return toNumpy(c.getCenter()); }, "ValueError for a flat circle (collinear points).");
        circle.def("getSquaredRadius", &Circle::getSquaredRadius);
        circle.def("getRadius", &Circle::getRadius);
        circle.def("getPlane", &Circle::getPlane);
        circle.def(
          "getNormal", [](const Circle &c) { return toNumpy(c.getNormal()); });

        auto plane = defineMultivectorClass<Plane>(m, "Plane", "The plane P1 ^ P2 ^ P3 ^ ei.", [](const Plane &x) {
            return describedOr(x, "Plane", [](const Plane &p) { return "normal " + tuple(p.getNormal()) + ", distance " + number(p.getDistance()); });
        });
        plane.def(py::init<>());
        plane.def(py::init<const Point &, const Point &, const Point &>(), py::arg("p1"), py::arg("p2"), py::arg("p3"));
        plane.def(py::init([](py::handle value) { return fromPoints<Plane>(value, "Plane"); }), py::arg("multivector"));
        plane.def_static(
          "fromNormalAndDistance",
          [](py::handle normal, py::handle distance) { return Plane::fromNormalAndDistance(toEigen<3>(normal, "normal"), toScalar(distance, "distance")); },
          py::arg("normal"), py::arg("distance"), "The plane {x : n.x = distance} for a unit normal n.");
        plane.def("getDual", &Plane::getDual);
        plane.def(
          "getNormal", [](const Plane &p) { return toNumpy(p.getNormal()); }, "Unit normal; ValueError when degenerate.");
        plane.def("getDistance", &Plane::getDistance);

        auto sphere = defineMultivectorClass<Sphere>(m, "Sphere", "The sphere P1 ^ P2 ^ P3 ^ P4.", [](const Sphere &x) {
            return describedOr(x, "Sphere", [](const Sphere &s) { return "center " + tuple(s.getCenter()) + ", " + radiusText(s.getSquaredRadius()); });
        });
        sphere.def(py::init<>());
        sphere.def(py::init<const Point &, const Point &, const Point &, const Point &>(), py::arg("p1"), py::arg("p2"), py::arg("p3"),
                   py::arg("p4"));
        sphere.def(py::init([](const Point &center, py::handle radius) { return Sphere(center, toScalar(radius, "radius")); }), py::arg("center"),
                   py::arg("radius"));
        sphere.def(py::init([](py::handle value) { return fromPoints<Sphere>(value, "Sphere"); }), py::arg("multivector"));
        sphere.def_static(
          "fromCenterAndSquaredRadius",
          [](py::handle center, py::handle squared_radius) {
              return Sphere::fromCenterAndSquaredRadius(toEigen<3>(center, "center"), toScalar(squared_radius, "squared_radius"));
          },
          py::arg("center"), py::arg("squared_radius"), "Negative squared radius: an imaginary sphere.");
        sphere.def("getDual", &Sphere::getDual);
        sphere.def(
          "getCenter", [](const Sphere &s) { return toNumpy(s.getCenter()); }, "ValueError for a flat sphere (coplanar points).");
        sphere.def("getSquaredRadius", &Sphere::getSquaredRadius);
        sphere.def("getRadius", &Sphere::getRadius);
    }

    void bindIncidence(py::module_ &m)
    {
        m.def(
          "intersect", [](const Line &l, const Plane &p) { return gafro::intersect(l, p); }, py::arg("line"), py::arg("plane"),
          "The intersection point, or None when parallel.");
        m.def(
          "intersect", [](const Plane &a, const Plane &b) { return gafro::intersect(a, b); }, py::arg("a"), py::arg("b"),
          "The intersection line, or None when parallel.");
        m.def(
          "intersect", [](const Sphere &a, const Sphere &b) { return gafro::intersect(a, b); }, py::arg("a"), py::arg("b"),
          "The intersection circle, or None when the spheres do not meet in a real circle.");
        m.def(
          "intersect", [](const Line &l, const Sphere &s) { return gafro::intersect(l, s); }, py::arg("line"), py::arg("sphere"),
          "The two intersection points, or None when the line misses the sphere.");

        m.def(
          "reflect", [](const Plane &p, const Point &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"));
        m.def(
          "reflect", [](const Plane &p, const PointPair &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"));
        m.def(
          "reflect", [](const Plane &p, const Line &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"));
        m.def(
          "reflect", [](const Plane &p, const Circle &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"));
        m.def(
          "reflect", [](const Plane &p, const Plane &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"));
        m.def(
          "reflect", [](const Plane &p, const Sphere &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"));

        m.def(
          "project", [](const Point &x, const Plane &p) { return gafro::project(x, p); }, py::arg("point"), py::arg("plane"));
        m.def(
          "project", [](const Point &x, const Line &l) { return gafro::project(x, l); }, py::arg("point"), py::arg("line"));
        m.def(
          "project", [](const Point &x, const Sphere &s) { return gafro::project(x, s); }, py::arg("point"), py::arg("sphere"),
          "The closest point of the sphere; ValueError for its centre.");

        m.def(
          "distance", [](const Point &a, const Point &b) { return gafro::distance(a, b); }, py::arg("a"), py::arg("b"));
        m.def(
          "distance", [](const Point &a, const Plane &p) { return gafro::distance(a, p); }, py::arg("point"), py::arg("plane"),
          "Signed: positive on the side the normal points to.");
        m.def(
          "distance", [](const Point &a, const Line &l) { return gafro::distance(a, l); }, py::arg("point"), py::arg("line"));
        m.def(
          "distance", [](const Point &a, const Sphere &s) { return gafro::distance(a, s); }, py::arg("point"), py::arg("sphere"),
          "Signed distance from the surface, negative inside.");
    }

}  // namespace gafro_python
