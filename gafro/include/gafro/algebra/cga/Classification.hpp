// What a multivector is: the primitive it represents, with that primitive's Euclidean parameters, or why it
// represents none.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <gafro/algebra/Algebra.hpp>
#include <string>
#include <vector>

namespace gafro
{
    /// What classify() finds a multivector to be. The forms are those of the primitives' classes (a point
    /// w (e0 + x + 0.5 |x|^2 ei), a point pair P1 ^ P2, ...), each up to a non-zero scalar factor w.
    enum class MultivectorKind
    {
        /// No primitive: Classification::reason says why.
        none,
        /// Grade 1: w (e0 + x + 0.5 |x|^2 ei).
        point,
        /// Grade 1: w ei.
        point_at_infinity,
        /// Grade 1: w (e0 + c + 0.5 (|c|^2 - r^2) ei) with r^2 not zero, the dual of the sphere of centre c and
        /// squared radius r^2 (negative: an imaginary sphere).
        dual_sphere,
        /// Grade 1 without weight: w (n + d ei), the dual of the plane n . x = d.
        dual_plane,
        /// Grade 2: P1 ^ P2 of two distinct points (a real pair).
        point_pair,
        /// Grade 3: P1 ^ P2 ^ ei.
        line,
        /// Grade 3: P1 ^ P2 ^ P3, real or imaginary (the meet of a plane and an imaginary sphere).
        circle,
        /// Grade 4: P1 ^ P2 ^ P3 ^ ei.
        plane,
        /// Grade 4: P1 ^ P2 ^ P3 ^ P4, real or imaginary (the undual of an imaginary dual sphere).
        sphere
    };

    /// "none", "point", "point at infinity", "dual sphere", "dual plane", "point pair", "line", "circle", "plane",
    /// "sphere".
    constexpr const char *kindName(MultivectorKind kind)
    {
        switch (kind)
        {
            case MultivectorKind::point:
                return "point";
            case MultivectorKind::point_at_infinity:
                return "point at infinity";
            case MultivectorKind::dual_sphere:
                return "dual sphere";
            case MultivectorKind::dual_plane:
                return "dual plane";
            case MultivectorKind::point_pair:
                return "point pair";
            case MultivectorKind::line:
                return "line";
            case MultivectorKind::circle:
                return "circle";
            case MultivectorKind::plane:
                return "plane";
            case MultivectorKind::sphere:
                return "sphere";
            case MultivectorKind::none:
                break;
        }
        return "none";
    }

    /// What a multivector is, with the Euclidean parameters of the primitive it represents. The parameters a
    /// kind does not have are zero.
    template <class T>
    struct Classification
    {
        using Vector = Eigen::Matrix<T, 3, 1>;

        MultivectorKind kind = MultivectorKind::none;
        /// The grades that have a coefficient above the floor (Tolerance<T>::classificationFloor() times the
        /// largest coefficient), ascending: one for every kind but none; for none, empty (the zero multivector,
        /// or a coefficient that is not finite), several (mixed grades) or the one grade that holds no primitive.
        std::vector<int> grades;
        /// point: the position x.
        Vector position = Vector::Zero();
        /// dual_sphere, circle, sphere: the centre.
        Vector center = Vector::Zero();
        /// point_pair: the two points. For P1 ^ P2 times a positive factor, first is P1 and second P2; a
        /// negative factor swaps them.
        Vector first = Vector::Zero();
        Vector second = Vector::Zero();
        /// line: the point of the line closest to the origin.
        Vector point = Vector::Zero();
        /// line: the unit direction, from P1 towards P2 for P1 ^ P2 ^ ei times a positive factor.
        Vector direction = Vector::Zero();
        /// circle: the unit normal of its plane, along (x2 - x1) x (x3 - x1) for P1 ^ P2 ^ P3 times a positive
        /// factor. plane, dual_plane: the unit normal n of the plane n . x = distance, along (x2 - x1) x (x3 - x1)
        /// for P1 ^ P2 ^ P3 ^ ei times a positive factor.
        Vector normal = Vector::Zero();
        /// plane, dual_plane: the signed distance of the plane from the origin along the normal.
        T distance = T(0);
        /// dual_sphere, circle, sphere: the squared radius, negative for an imaginary primitive (which has no
        /// real points); zero only for a circle or sphere of no extent.
        T squared_radius = T(0);
        /// dual_sphere, circle, sphere: sqrt(|squared_radius|).
        T radius = T(0);
        /// none: why the multivector is no primitive, in words ("the zero multivector", "a multivector of mixed
        /// grades (0, 2, 4), even like a versor (rotor, translator, motor): not a primitive", ...).
        std::string reason;

        /// A dual sphere, circle or sphere of negative squared radius.
        [[nodiscard]] bool imaginary() const
        {
            return squared_radius < T(0);
        }

        /// The grade of the primitive, -1 for none of several grades or of none.
        [[nodiscard]] int grade() const
        {
            return grades.size() == 1 ? grades.front() : -1;
        }
    };

    /// What the multivector is: a point, point pair, line, circle, plane or sphere, the dual form of a sphere
    /// or plane, a point at infinity, or none (with the reason).
    ///
    /// The grades are found first: coefficients at most Tolerance<T>::classificationFloor() times the largest are
    /// rounding residues and count for no grade. A multivector of several grades is none (a versor, a sum of
    /// primitives), and so are the zero multivector, scalars and multiples of the pseudoscalar.
    ///
    /// Grade 1, a e0 + x + b ei: with a weight a (|a| above Tolerance<T>::classificationWeight() times the largest
    /// coefficient) the centre is c = x / a and the squared radius r^2 = |c|^2 - 2 b / a; a point when |r^2| is
    /// at most Tolerance<T>::classificationPoint() (1 + |c|^2), a dual sphere otherwise. Without weight, a dual
    /// plane of normal x / |x| and distance b / |x| when x is above the floor, a multiple of ei (the point at
    /// infinity) otherwise.
    ///
    /// Grades 2 to 4: the candidate primitive is the one of that grade (grade 3: a line when the blades without ei
    /// are at most Tolerance<T>::classificationMatch() times the largest coefficient, a circle otherwise; grade 4:
    /// a plane when e0123 is, a sphere otherwise). Its Euclidean parameters are read off the coefficients of its
    /// blades above the floor, with the accessors of its class (PointPair::getPoints, Line::getDirection, ...), and
    /// the primitive is rebuilt from them (PointPair(P1, P2), Line::fromPointAndDirection, ...). The multivector
    /// is that primitive when it equals the rebuilt one up to a scalar factor: |X - s R| <= m |X| for the best
    /// factor s = X.R / R.R, with |.| the Euclidean norm of the 32 coefficients and m
    /// Tolerance<T>::classificationMatch(). Otherwise (an imaginary point pair, a Euclidean bivector, a
    /// degenerate blade, a sum of blades of one grade) it is none.
    ///
    /// Far from the origin: the representation loses precision there (a point's ei coefficient is |x|^2 / 2),
    /// and the weights above are compared with the largest coefficient, which grows with the squared distance.
    /// In double precision a point of unit weight farther than about 4.5e4 from the origin reads as a dual plane,
    /// a sphere whose centre is farther than about 1.4e3 as a plane or none (its e0123 coefficient, the weight of
    /// its dual, falls under the match tolerance), and a point pair farther than about 1e4 is none (PointPair's
    /// accessors find it degenerate). Lines and planes are read at 1e5, circles there when their radius is not small
    /// against the distance (a small circle far away is lost to rounding in the coefficients themselves).
    ///
    /// Throws nothing but std::bad_alloc. The parameters are finite for a multivector of finite coefficients; a
    /// coefficient that is not finite makes the multivector none. T: float, double or long double.
    template <std::floating_point T, int... blades>
    [[nodiscard]] Classification<T> classify(const Multivector<T, blades...> &multivector);

}  // namespace gafro
