// The incidence functions of the primitives: intersections, reflections, projections and distances.
#include "bindings.hpp"

namespace gafro_python
{
    namespace
    {
        using Point = gafro::Point<double>;
        using PointPair = gafro::PointPair<double>;
        using Line = gafro::Line<double>;
        using Circle = gafro::Circle<double>;
        using Plane = gafro::Plane<double>;
        using Sphere = gafro::Sphere<double>;
    }  // namespace

    void bindIncidence(py::module_ &m)
    {
        m.def(
          "intersect", [](const Line &l, const Plane &p) { return gafro::intersect(l, p); }, py::arg("line"), py::arg("plane"),
          "The intersection point of a line and a plane, or None when they are parallel (or the line lies in the plane).");
        m.def(
          "intersect", [](const Plane &a, const Plane &b) { return gafro::intersect(a, b); }, py::arg("a"), py::arg("b"),
          "The intersection line of two planes, or None when they are parallel.");
        m.def(
          "intersect", [](const Sphere &a, const Sphere &b) { return gafro::intersect(a, b); }, py::arg("a"), py::arg("b"),
          "The intersection circle of two spheres, or None when they do not meet in a real circle.");
        m.def(
          "intersect", [](const Line &l, const Sphere &s) { return gafro::intersect(l, s); }, py::arg("line"), py::arg("sphere"),
          "The two intersection points of a line and a sphere, or None when the line misses the sphere.");

        const char *reflection = "The reflection of the object in the plane: (-1)^k p X p^-1 for the dual plane p and the grade k of X; the "
                                 "object's type.";
        m.def(
          "reflect", [](const Plane &p, const Point &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"), reflection);
        m.def(
          "reflect", [](const Plane &p, const PointPair &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"), reflection);
        m.def(
          "reflect", [](const Plane &p, const Line &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"), reflection);
        m.def(
          "reflect", [](const Plane &p, const Circle &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"), reflection);
        m.def(
          "reflect", [](const Plane &p, const Plane &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"), reflection);
        m.def(
          "reflect", [](const Plane &p, const Sphere &x) { return gafro::reflect(p, x); }, py::arg("plane"), py::arg("object"), reflection);

        m.def(
          "project", [](const Point &x, const Plane &p) { return gafro::project(x, p); }, py::arg("point"), py::arg("plane"),
          "The orthogonal projection of a point onto a plane: its closest point of the plane.");
        m.def(
          "project", [](const Point &x, const Line &l) { return gafro::project(x, l); }, py::arg("point"), py::arg("line"),
          "The orthogonal projection of a point onto a line: its closest point of the line.");
        m.def(
          "project", [](const Point &x, const Sphere &s) { return gafro::project(x, s); }, py::arg("point"), py::arg("sphere"),
          "The closest point of the sphere; ValueError for its centre.");

        m.def(
          "distance", [](const Point &a, const Point &b) { return gafro::distance(a, b); }, py::arg("a"), py::arg("b"),
          "The Euclidean distance of two points, sqrt(-2 P.Q / (w_P w_Q)) (metres).");
        m.def(
          "distance", [](const Point &a, const Plane &p) { return gafro::distance(a, p); }, py::arg("point"), py::arg("plane"),
          "The signed distance of a point from a plane: positive on the side the normal points to.");
        m.def(
          "distance", [](const Point &a, const Line &l) { return gafro::distance(a, l); }, py::arg("point"), py::arg("line"),
          "The distance of a point from a line.");
        m.def(
          "distance", [](const Point &a, const Sphere &s) { return gafro::distance(a, s); }, py::arg("point"), py::arg("sphere"),
          "The signed distance of a point from the sphere's surface, negative inside.");
    }

}  // namespace gafro_python
