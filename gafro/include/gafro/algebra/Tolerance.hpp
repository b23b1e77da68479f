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
    };

}  // namespace gafro
