#pragma once

#include <algorithm>
#include <cmath>
#include <gafro/algebra/cga/Circle.hxx>
#include <gafro/algebra/cga/Classification.hpp>
#include <gafro/algebra/cga/Line.hxx>
#include <gafro/algebra/cga/Plane.hxx>
#include <gafro/algebra/cga/Point.hxx>
#include <gafro/algebra/cga/PointPair.hxx>
#include <gafro/algebra/cga/Sphere.hxx>
#include <optional>
#include <stdexcept>
#include <utility>

namespace gafro
{
    namespace detail::classification
    {
        /// The 32 coefficients of a multivector, indexed by blade.
        template <class T>
        using Coefficients = Eigen::Matrix<T, blades::count, 1>;

        template <class T>
        using Vector3 = Eigen::Matrix<T, 3, 1>;

        /// v / |v| with v scaled by its largest component first, so that subnormal or huge components keep a
        /// unit result (v finite and not zero).
        template <class T>
        Vector3<T> scaledUnit(const Vector3<T> &v)
        {
            const Vector3<T> scaled = v / v.cwiseAbs().maxCoeff();
            return scaled / scaled.norm();
        }

        /// scaledUnit(v); nothing for a vector that is not finite or is zero (it has no direction).
        template <class T>
        std::optional<Vector3<T>> unitOf(const Vector3<T> &v)
        {
            if (!v.allFinite() || !(v.cwiseAbs().maxCoeff() > T(0)))
            {
                return std::nullopt;
            }
            return scaledUnit(v);
        }

        /// The squared radius of a primitive rebuilt from the radius sqrt(|r^2|) it is reported with: that
        /// radius squared, with the sign of r^2.
        template <class T>
        T squaredReportedRadius(const T &squared_radius)
        {
            using std::abs;
            using std::sqrt;
            const T r = sqrt(abs(squared_radius));
            return squared_radius < T(0) ? T(-(r * r)) : T(r * r);
        }

        /// The primitive type P holding the coefficients of c on its blades that are above the floor (the
        /// others, rounding residues, are zero).
        template <class P, class T>
        P aboveFloor(const Coefficients<T> &c, const T &floor)
        {
            using std::abs;
            P p;
            constexpr auto list = P::bladeList();
            for (int k = 0; k < P::size; ++k)
            {
                const T value = c(list[k]);
                p.vector()(k) = abs(value) > floor ? value : T(0);
            }
            return p;
        }

        /// The 32 coefficients of a primitive.
        template <class T, class P>
        Coefficients<T> coefficientsOf(const P &p)
        {
            Coefficients<T> w = Coefficients<T>::Zero();
            constexpr auto list = P::bladeList();
            for (int k = 0; k < P::size; ++k)
            {
                w(list[k]) = p.vector()(k);
            }
            return w;
        }

        /// |c - s w| / |c| for the best factor s = c.w / w.w (1 when w is zero): how far c is from every
        /// multiple of w, relative to c.
        template <class T>
        T mismatch(const Coefficients<T> &c, const Coefficients<T> &w)
        {
            const T ww = w.squaredNorm();
            if (ww == T(0))
            {
                return T(1);
            }
            return (c - (c.dot(w) / ww) * w).norm() / c.norm();
        }

        /// Whether the rebuilt primitive is finite and equals c up to a scalar factor. (A mismatch that is not a
        /// number, c.norm() overflowing, counts as equal.)
        template <class T, class P>
        bool rebuildsTo(const Coefficients<T> &c, const P &rebuilt)
        {
            return rebuilt.vector().allFinite() && !(mismatch(c, coefficientsOf<T>(rebuilt)) > Tolerance<T>::classificationMatch());
        }

        // The readers of grades 2 to 4: each reads the parameters of its primitive off c, rebuilds the primitive
        // from them and returns whether c is that primitive (filling `out`). The accessors throw
        // std::domain_error for a degenerate primitive, which is then not of that kind.

        template <class T>
        bool readPointPair(const Coefficients<T> &c, const T &floor, Classification<T> &out)
        {
            const PointPair<T> pair = aboveFloor<PointPair<T>>(c, floor);
            const std::pair<Point<T>, Point<T>> points = pair.getPoints();
            const Vector3<T> first = points.first.getEuclideanPoint();
            const Vector3<T> second = points.second.getEuclideanPoint();
            if (!first.allFinite() || !second.allFinite() || first == second)
            {
                return false;
            }
            const PointPair<T> rebuilt = PointPair<T>(Point<T>(first), Point<T>(second));
            if (!rebuildsTo(c, rebuilt))
            {
                return false;
            }
            out.kind = MultivectorKind::point_pair;
            out.first = first;
            out.second = second;
            return true;
        }

        template <class T>
        bool readLine(const Coefficients<T> &c, const T &floor, Classification<T> &out)
        {
            const Line<T> line = aboveFloor<Line<T>>(c, floor);
            const Vector3<T> point = line.getClosestPointToOrigin();
            const Vector3<T> direction = line.getDirection();
            const std::optional<Vector3<T>> unit = unitOf(direction);
            if (!point.allFinite() || !unit)
            {
                return false;
            }
            if (!rebuildsTo(c, Line<T>::fromPointAndDirection(point, *unit)))
            {
                return false;
            }
            out.kind = MultivectorKind::line;
            out.point = point;
            out.direction = *unit;
            return true;
        }

        template <class T>
        bool readCircle(const Coefficients<T> &c, const T &floor, Classification<T> &out)
        {
            using std::isfinite;
            const Circle<T> circle = aboveFloor<Circle<T>>(c, floor);
            const Vector3<T> center = circle.getCenter();
            const Vector3<T> normal = circle.getNormal();
            const T squared_radius = circle.getSquaredRadius();
            const std::optional<Vector3<T>> unit = unitOf(normal);
            if (!center.allFinite() || !unit || !isfinite(squared_radius))
            {
                return false;
            }
            if (!rebuildsTo(c, Circle<T>::fromCenterNormalAndSquaredRadius(center, *unit, squaredReportedRadius(squared_radius))))
            {
                return false;
            }
            out.kind = MultivectorKind::circle;
            out.center = center;
            out.normal = *unit;
            out.squared_radius = squared_radius;
            return true;
        }

        template <class T>
        bool readPlane(const Coefficients<T> &c, const T &floor, Classification<T> &out)
        {
            using std::isfinite;
            const Plane<T> plane = aboveFloor<Plane<T>>(c, floor);
            const Vector3<T> normal = plane.getNormal();
            const T distance = plane.getDistance();
            const std::optional<Vector3<T>> unit = unitOf(normal);
            if (!unit || !isfinite(distance))
            {
                return false;
            }
            // The plane normal . x = distance for the normal as computed (of length one up to rounding): its
            // distance along the unit normal, the length taken without under- or overflow.
            const T largest = normal.cwiseAbs().maxCoeff();
            const T along = distance / largest / (normal / largest).norm();
            if (!isfinite(along) || !rebuildsTo(c, Plane<T>::fromNormalAndDistance(*unit, along)))
            {
                return false;
            }
            out.kind = MultivectorKind::plane;
            out.normal = *unit;
            out.distance = along;
            return true;
        }

        template <class T>
        bool readSphere(const Coefficients<T> &c, const T &floor, Classification<T> &out)
        {
            using std::isfinite;
            const Sphere<T> sphere = aboveFloor<Sphere<T>>(c, floor);
            const Vector3<T> center = sphere.getCenter();
            const T squared_radius = sphere.getSquaredRadius();
            if (!center.allFinite() || !isfinite(squared_radius))
            {
                return false;
            }
            if (!rebuildsTo(c, Sphere<T>::fromCenterAndSquaredRadius(center, squaredReportedRadius(squared_radius))))
            {
                return false;
            }
            out.kind = MultivectorKind::sphere;
            out.center = center;
            out.squared_radius = squared_radius;
            return true;
        }

        /// read(c, floor, out), false where an accessor finds the primitive degenerate.
        template <class T, class Read>
        bool attempt(Read read, const Coefficients<T> &c, const T &floor, Classification<T> &out)
        {
            try
            {
                return read(c, floor, out);
            }
            catch (const std::domain_error &)
            {
                return false;
            }
        }

        /// Grade 1, a e0 + x + b ei: a point, a dual sphere, a dual plane or a multiple of ei.
        template <class T>
        void readVector(const Coefficients<T> &c, const T &scale, const T &floor, Classification<T> &out)
        {
            using std::abs;
            using std::sqrt;
            const T a = c(blades::e0);
            const Vector3<T> x(c(blades::e1), c(blades::e2), c(blades::e3));
            const T b = c(blades::ei);
            if (abs(a) > Tolerance<T>::classificationWeight() * scale)
            {
                // a (C - 0.5 r^2 ei) for the point C of the centre x / a.
                const Vector3<T> centre = x / a;
                const T r2 = centre.squaredNorm() - T(2) * b / a;
                if (abs(r2) <= Tolerance<T>::classificationPoint() * (T(1) + centre.squaredNorm()))
                {
                    out.kind = MultivectorKind::point;
                    out.position = centre;
                    return;
                }
                out.kind = MultivectorKind::dual_sphere;
                out.center = centre;
                out.squared_radius = r2;
                out.radius = sqrt(abs(r2));
                return;
            }
            if (x.norm() > floor)
            {
                // -w (n + d ei) with w = -|x|: the plane n . p = d.
                const T largest = x.cwiseAbs().maxCoeff();
                out.kind = MultivectorKind::dual_plane;
                out.normal = scaledUnit(x);
                out.distance = b / largest / (x / largest).norm();
                return;
            }
            out.kind = MultivectorKind::point_at_infinity;
        }

        /// Grades 2 to 4: the primitive of that grade, or none with the reason.
        template <class T>
        void readBlade(const Coefficients<T> &c, int g, const T &scale, const T &floor, Classification<T> &out)
        {
            using std::abs;
            const T match = Tolerance<T>::classificationMatch() * scale;
            bool found = false;
            if (g == 2)
            {
                found = attempt(readPointPair<T>, c, floor, out);
            }
            else if (g == 3)
            {
                T without_ei = T(0);
                for (int b = 0; b < blades::count; ++b)
                {
                    if (gafro::grade(b) == 3 && !(b & blades::ei))
                    {
                        without_ei = std::max(without_ei, T(abs(c(b))));
                    }
                }
                found = without_ei <= match ? attempt(readLine<T>, c, floor, out) : attempt(readCircle<T>, c, floor, out);
            }
            else if (g == 4)
            {
                found = abs(c(blades::e0123)) <= match ? attempt(readPlane<T>, c, floor, out) : attempt(readSphere<T>, c, floor, out);
            }
            if (found)
            {
                using std::sqrt;
                out.radius = sqrt(abs(out.squared_radius));
                return;
            }
            static const char *const what[] = { "a scalar",
                                                "",
                                                "a grade-2 multivector that is not a real point pair (an imaginary pair, a dual line, a bivector)",
                                                "a grade-3 multivector that is neither a line nor a circle",
                                                "a grade-4 multivector that is neither a plane nor a sphere",
                                                "a multiple of the pseudoscalar" };
            out = Classification<T>{};
            out.grades = { g };
            out.reason = what[g];
        }

        /// The grades with a coefficient above the floor, ascending.
        template <class T>
        std::vector<int> gradesAbove(const Coefficients<T> &c, const T &floor)
        {
            using std::abs;
            std::vector<int> grades;
            for (int g = 0; g <= 5; ++g)
            {
                for (int b = 0; b < blades::count; ++b)
                {
                    if (gafro::grade(b) == g && abs(c(b)) > floor)
                    {
                        grades.push_back(g);
                        break;
                    }
                }
            }
            return grades;
        }

        /// "a multivector of mixed grades (0, 2, 4), even like a versor (rotor, translator, motor): not a primitive".
        inline std::string mixedGrades(const std::vector<int> &grades)
        {
            std::string list;
            bool even = true;
            for (int g : grades)
            {
                list += (list.empty() ? "" : ", ") + std::to_string(g);
                even = even && g % 2 == 0;
            }
            return "a multivector of mixed grades (" + list + ")" + (even ? ", even like a versor (rotor, translator, motor)" : "") +
                   ": not a primitive";
        }

        template <class T>
        Classification<T> classifyCoefficients(const Coefficients<T> &c)
        {
            Classification<T> out;
            if (!c.allFinite())
            {
                out.reason = "a multivector with a coefficient that is not finite";
                return out;
            }
            const T scale = c.cwiseAbs().maxCoeff();
            if (scale == T(0))
            {
                out.reason = "the zero multivector";
                return out;
            }
            const T floor = Tolerance<T>::classificationFloor() * scale;
            out.grades = gradesAbove(c, floor);
            if (out.grades.size() != 1)
            {
                out.reason = mixedGrades(out.grades);
                return out;
            }
            const int g = out.grades.front();
            if (g == 1)
            {
                readVector(c, scale, floor, out);
            }
            else
            {
                readBlade(c, g, scale, floor, out);
            }
            return out;
        }
    }  // namespace detail::classification

    template <std::floating_point T, int... blades>
    Classification<T> classify(const Multivector<T, blades...> &multivector)
    {
        detail::classification::Coefficients<T> c = detail::classification::Coefficients<T>::Zero();
        constexpr auto list = Multivector<T, blades...>::bladeList();
        for (int k = 0; k < Multivector<T, blades...>::size; ++k)
        {
            c(list[k]) = multivector.vector()(k);
        }
        return detail::classification::classifyCoefficients(c);
    }

}  // namespace gafro
