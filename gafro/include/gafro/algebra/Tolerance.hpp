// Numerical tolerances, in one place per scalar type.
//
// Every threshold in gafro (series branches near zero, degeneracy checks, "is this coefficient a
// structural zero" checks) is taken from Tolerance<T>, so float, double and automatic-differentiation
// scalars use thresholds that fit their precision. For Eigen::AutoDiffScalar the thresholds are those
// of its value type, and branches are taken on the value.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

namespace Eigen
{
    template <typename DerivativeType>
    class AutoDiffScalar;
}

namespace gafro
{
    template <class T>
    struct ScalarTraits
    {
        static_assert(std::is_floating_point_v<T>, "gafro scalars are float, double, long double or Eigen::AutoDiffScalar");
        using Real = T;

        static Real value(const T &x)
        {
            return x;
        }
    };

    template <class D>
    struct ScalarTraits<Eigen::AutoDiffScalar<D>>
    {
        using Real = typename std::remove_cvref_t<D>::Scalar;

        static Real value(const Eigen::AutoDiffScalar<D> &x)
        {
            return x.value();
        }
    };

    /// The real value of a scalar (the value of an automatic-differentiation scalar), for branching.
    template <class T>
    typename ScalarTraits<T>::Real valueOf(const T &x)
    {
        return ScalarTraits<T>::value(x);
    }

    template <class T>
    struct Tolerance
    {
        using Real = typename ScalarTraits<T>::Real;

        /// Machine epsilon of the scalar type.
        static constexpr Real epsilon()
        {
            return std::numeric_limits<Real>::epsilon();
        }

        /// Relative size under which a computed coefficient counts as a rounding residue of an exact zero
        /// (used e.g. to recognise that X * ~X is a scalar).
        static constexpr Real roundoff()
        {
            return Real(256) * epsilon();
        }

        /// Relative weight under which a primitive is degenerate (coincident or collinear construction
        /// points, parallel flats): sqrt(epsilon).
        static Real degenerate()
        {
            using std::sqrt;
            static const Real value = sqrt(epsilon());  // computed once: it is on the path of every accessor
            return value;
        }

        /// Angle below which exp, log and their Jacobians switch to Taylor series, which are kept to the
        /// sixth power. At epsilon^(1/8) the truncation error (angle^8 times a small coefficient) is below
        /// epsilon, and the closed forms above it lose at most epsilon / angle^4 = sqrt(epsilon) of relative
        /// accuracy in their most cancelling coefficient, which multiplies a term of order angle^3.
        static Real seriesAngle()
        {
            using std::sqrt;
            return sqrt(sqrt(sqrt(epsilon())));
        }

        /// Relative tolerance of physical model data (inertia tensors' symmetry, positive semi-definiteness and
        /// triangle inequality, relative to the largest entry): robot files carry about nine significant digits.
        static constexpr double modelData()
        {
            return 1e-9;
        }

        /// The largest violation of an inertia tensor's positive semi-definiteness or triangle inequality, relative
        /// to its principal moments, that counts as slight (measured tensors, placeholder frames): the robot-file
        /// loaders accept such a tensor with a warning (InertiaPolicy::warn) or balance it; a larger one is invalid.
        static constexpr double slightInertiaViolation()
        {
            return 0.1;
        }

        /// epsilon^(3/4) (about 2e-12 in double precision): the absolute regularisation of small damped systems
        /// (a floor on Levenberg-Marquardt damping and diagonals) and the distance within which a joint counts
        /// as resting on its limit.
        static Real regularisation()
        {
            using std::sqrt;
            static const Real value = sqrt(epsilon()) * sqrt(sqrt(epsilon()));
            return value;
        }

        // The four tolerances of classify() (gafro/algebra/cga/Classification.hpp), all relative. The values for
        // double (and long double) are those the rviz displays have always recognised multivectors with; float's
        // are wider, in proportion to its precision.

        /// A coefficient at most this times the largest one is a rounding residue of the others: it gives the
        /// multivector no grade of its own and is dropped before the primitive is read (1e-12; float 1e-5).
        static constexpr Real classificationFloor()
        {
            return std::is_same_v<Real, float> ? Real(1e-5) : Real(1e-12);
        }

        /// A multivector is the primitive rebuilt from the Euclidean parameters read off it when the two differ,
        /// after scaling the rebuilt one by the best factor, by at most this times the multivector's norm. Also
        /// the size (relative to the largest coefficient) under which the blades that tell a circle from a line
        /// (those without ei) and a sphere from a plane (e0123) count as absent (1e-6; float 1e-3).
        static constexpr Real classificationMatch()
        {
            return std::is_same_v<Real, float> ? Real(1e-3) : Real(1e-6);
        }

        /// A grade-1 multivector of weight w (its e0 coefficient) and centre c is the point c when its squared
        /// radius |c|^2 - 2 b / w (b: the ei coefficient) is at most this times 1 + |c|^2, otherwise a dual sphere
        /// (1e-10, that is 0.1 mm at 10 m; float 1e-5).
        static constexpr Real classificationPoint()
        {
            return std::is_same_v<Real, float> ? Real(1e-5) : Real(1e-10);
        }

        /// A grade-1 multivector whose weight is at most this times its largest coefficient (ei's included) has
        /// no weight: it is a dual plane, or a multiple of ei (1e-9; float 1e-4).
        static constexpr Real classificationWeight()
        {
            return std::is_same_v<Real, float> ? Real(1e-4) : Real(1e-9);
        }
    };

}  // namespace gafro
