// Tutorial 1: general multivectors and their products.
//
// gafro works in the conformal geometric algebra (CGA) G(4,1) of three-dimensional Euclidean space.
// Its 32 basis blades are outer products of the five basis vectors e0 (the origin), e1, e2, e3
// (the Euclidean directions) and ei (the point at infinity), with the metric
//     e1.e1 = e2.e2 = e3.e3 = 1,   e0.ei = -1,   e0.e0 = ei.ei = 0.
//
// A gafro::Multivector<T, blades...> stores only the blades it is declared with, so a Euclidean vector
// costs three numbers and not thirty-two. Products are lazy expressions: `a * b` is not computed until
// it is assigned to a Multivector or `.evaluate()` is called, and its type knows at compile time which
// blades can be nonzero.
//
// This program builds a few multivectors from parameter vectors and shows the basic operations:
// sum and difference, outer (^), inner (|) and geometric (*) products, reverse, inverse, dual, grade
// selection and norm. Each result is compared with a closed form computed with plain Eigen.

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

    /// Largest absolute entry of a difference of Eigen vectors.
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        std::cout << "=== Multivectors from parameter vectors ===\n";
        // Two Euclidean vectors a = a1 e1 + a2 e2 + a3 e3 and b. The template arguments list the stored
        // blades in ascending order of their index; the Eigen vector holds their coefficients in that order.
        using Vector3 = Multivector<double, blades::e1, blades::e2, blades::e3>;
        const Eigen::Vector3d a_coefficients(1.0, 2.0, -0.5);
        const Eigen::Vector3d b_coefficients(-0.3, 0.7, 1.5);
        const Vector3 a(a_coefficients);
        const Vector3 b(b_coefficients);
        std::cout << "a: " << a << "\n";
        std::cout << "b: " << b << "\n";

        // A general multivector with blades of several grades: a scalar, a vector part, a bivector and
        // a trivector (all within the Euclidean subalgebra spanned by e1, e2, e3).
        using General = Multivector<double, blades::scalar, blades::e1, blades::e2, blades::e12, blades::e3, blades::e13, blades::e23,
                                    blades::e123>;
        General::Parameters x_coefficients;
        x_coefficients << 2.0, 0.5, -1.0, 0.25, 0.75, -0.4, 0.3, 0.6;
        const General X(x_coefficients);
        std::cout << "X: " << X << "\n";

        std::cout << "\n=== Sum and difference ===\n";
        // Sums are taken blade by blade; the result type has the union of the blades of both operands.
        const auto sum = (a + b).evaluate();
        const auto difference = (a - b).evaluate();
        std::cout << "a + b: " << sum << "\n";
        std::cout << "a - b: " << difference << "\n";
        log.add("a + b against Eigen", maxAbsDiff(sum.vector(), a_coefficients + b_coefficients));
        log.add("a - b against Eigen", maxAbsDiff(difference.vector(), a_coefficients - b_coefficients));

        // Adding a vector and a bivector gives a mixed-grade multivector: the blades of both are kept.
        const auto mixed = (a + (a ^ b)).evaluate();
        std::cout << "a + (a ^ b): " << mixed << "\n";

        std::cout << "\n=== Outer product ===\n";
        // a ^ b is the oriented plane element spanned by a and b. Its coefficients are the 2x2 minors of
        // the coefficient matrix: (a ^ b)_12 = a1 b2 - a2 b1, and so on. It is antisymmetric, a ^ a = 0.
        const auto wedge = (a ^ b).evaluate();
        std::cout << "a ^ b: " << wedge << "\n";
        const Eigen::Vector3d &p = a_coefficients;
        const Eigen::Vector3d &q = b_coefficients;
        const Eigen::Vector3d minors(p.x() * q.y() - p.y() * q.x(), p.x() * q.z() - p.z() * q.x(), p.y() * q.z() - p.z() * q.y());
        log.add("a ^ b against the 2x2 minors",
                maxAbsDiff(Eigen::Vector3d(wedge.get<blades::e12>(), wedge.get<blades::e13>(), wedge.get<blades::e23>()), minors));
        const auto antisymmetry = ((a ^ b) + (b ^ a)).evaluate();
        std::cout << "a ^ b + b ^ a: " << antisymmetry << "\n";
        log.add("a ^ b = -(b ^ a)", antisymmetry.maxAbsCoefficient());
        // The outer product of three vectors is a volume element: the determinant times e123.
        const Vector3 c(Eigen::Vector3d(0.2, -1.1, 0.4));
        const auto volume = (a ^ b ^ c).evaluate();
        std::cout << "a ^ b ^ c: " << volume << "\n";
        Eigen::Matrix3d columns;
        columns << a_coefficients, b_coefficients, c.vector();
        log.add("a ^ b ^ c against det[a b c]", std::abs(volume.get<blades::e123>() - columns.determinant()));

        std::cout << "\n=== Inner product ===\n";
        // For two vectors the inner product is the metric: a | b = a.b, a scalar.
        const auto dot = (a | b).evaluate();
        std::cout << "a | b: " << dot << "\n";
        log.add("a | b against Eigen dot", std::abs(dot.get<blades::scalar>() - a_coefficients.dot(b_coefficients)));
        // The null basis vectors are not orthonormal: e0 | ei = -1 while e0 | e0 = ei | ei = 0.
        const Multivector<double, blades::e0> e0(Eigen::Matrix<double, 1, 1>(1.0));
        const Multivector<double, blades::ei> ei(Eigen::Matrix<double, 1, 1>(1.0));
        std::cout << "e0 | ei: " << (e0 | ei) << ",  e0 | e0: " << (e0 | e0) << ",  ei | ei: " << (ei | ei) << "\n";
        log.add("e0 | ei = -1", std::abs((e0 | ei).evaluate().get<blades::scalar>() + 1.0));
        // The left contraction of a vector onto a bivector lowers the grade:
        // c _| (a ^ b) = (c.a) b - (c.b) a.
        const auto contraction = leftContraction(c, a ^ b).evaluate();
        std::cout << "c _| (a ^ b): " << contraction << "\n";
        const Eigen::Vector3d expected_contraction =
          c.vector().dot(a_coefficients) * b_coefficients - c.vector().dot(b_coefficients) * a_coefficients;
        log.add("c _| (a ^ b) against (c.a) b - (c.b) a", maxAbsDiff(contraction.vector(), expected_contraction));

        std::cout << "\n=== Geometric product ===\n";
        // The geometric product of two vectors is the sum of inner and outer products:
        //     a b = a.b + a ^ b,
        // a scalar plus a bivector (a rotor, up to normalisation).
        const auto ab = (a * b).evaluate();
        std::cout << "a * b: " << ab << "\n";
        log.add("scalar part of a b = a.b", std::abs(ab.get<blades::scalar>() - a_coefficients.dot(b_coefficients)));
        log.add("bivector part of a b = a ^ b",
                maxAbsDiff(Eigen::Vector3d(ab.get<blades::e12>(), ab.get<blades::e13>(), ab.get<blades::e23>()), minors));
        // Symmetrising removes the bivector: a b + b a = 2 a.b.
        const auto symmetric = (a * b + b * a).evaluate();
        std::cout << "a * b + b * a: " << symmetric << "\n";
        log.add("a b + b a = 2 a.b",
                std::abs(symmetric.get<blades::scalar>() - 2.0 * a_coefficients.dot(b_coefficients)) +
                  Eigen::Vector3d(symmetric.get<blades::e12>(), symmetric.get<blades::e13>(), symmetric.get<blades::e23>()).cwiseAbs().maxCoeff());
        // A vector squares to its squared length: a a = |a|^2.
        const auto aa = (a * a).evaluate();
        std::cout << "a * a: " << aa << "\n";
        log.add("a a = |a|^2", std::abs(aa.get<blades::scalar>() - a_coefficients.squaredNorm()));
        // The geometric product is associative, (a b) c = a (b c).
        const auto left_first = ((a * b) * c).evaluate();
        const auto right_first = (a * (b * c)).evaluate();
        std::cout << "(a * b) * c: " << left_first << "\n";
        log.add("(a b) c = a (b c)", (left_first - right_first).evaluate().maxAbsCoefficient());
        // The product of two general multivectors: X * X.
        std::cout << "X * X: " << (X * X) << "\n";

        std::cout << "\n=== Reverse ===\n";
        // The reverse ~X reverses the order of the vectors in each blade, which multiplies a blade of
        // grade g by (-1)^(g(g-1)/2): grades 0, 1 keep their sign, grades 2, 3 change it.
        const General X_reverse = X.reverse();
        std::cout << "~X: " << X_reverse << "\n";
        General::Parameters signs;
        signs << 1, 1, 1, -1, 1, -1, -1, -1;  // scalar, e1, e2, e12, e3, e13, e23, e123
        log.add("~X against the grade signs", maxAbsDiff(X_reverse.vector(), Eigen::Matrix<double, 8, 1>(signs.cwiseProduct(x_coefficients))));
        // The reverse of a product is the product of the reverses in the opposite order.
        log.add("~(a b) = b a", (reverse(a * b) - b * a).evaluate().maxAbsCoefficient());

        std::cout << "\n=== Inverse ===\n";
        // A non-null vector is invertible: a^-1 = a / |a|^2.
        const Vector3 a_inverse = a.inverse();
        std::cout << "a^-1: " << a_inverse << "\n";
        log.add("a^-1 against a / |a|^2", maxAbsDiff(a_inverse.vector(), Eigen::Vector3d(a_coefficients / a_coefficients.squaredNorm())));
        // A scalar plus a vector, Y = s + y, is not a versor (Y ~Y is not a scalar), so gafro inverts it
        // by solving the linear system of the left multiplication. The closed form is
        //     Y^-1 = (s - y) / (s^2 - |y|^2),   since (s + y)(s - y) = s^2 - y^2.
        using ScalarVector = Multivector<double, blades::scalar, blades::e1, blades::e2, blades::e3>;
        const ScalarVector Y(Eigen::Vector4d(2.0, 0.3, -0.4, 1.2));
        const ScalarVector Y_inverse = Y.inverse();
        std::cout << "Y: " << Y << "\n";
        std::cout << "Y^-1: " << Y_inverse << "\n";
        const double s = 2.0;
        const Eigen::Vector3d y(0.3, -0.4, 1.2);
        const Eigen::Vector4d expected_Y_inverse = Eigen::Vector4d(s, -y.x(), -y.y(), -y.z()) / (s * s - y.squaredNorm());
        log.add("Y^-1 against (s - y) / (s^2 - |y|^2)", maxAbsDiff(Y_inverse.vector(), expected_Y_inverse));
        // The general multivector X: check X X^-1 = X^-1 X = 1.
        const General X_inverse = X.inverse();
        std::cout << "X^-1: " << X_inverse << "\n";
        const auto X_times_inverse = (X * X_inverse).evaluate();
        const auto inverse_times_X = (X_inverse * X).evaluate();
        std::cout << "X * X^-1: " << X_times_inverse << "\n";
        const Multivector<double, blades::scalar> one(1.0);
        log.add("X X^-1 = 1", (X_times_inverse - one).evaluate().maxAbsCoefficient());
        log.add("X^-1 X = 1", (inverse_times_X - one).evaluate().maxAbsCoefficient());
        // A conformal point is a null vector (P.P = 0), so it has no inverse.
        try
        {
            (void)Point<double>(1.0, 2.0, 3.0).inverse();
            std::cout << "point inverse: unexpectedly succeeded\n";
            log.add("a point has no inverse", 1.0);
        }
        catch (const std::domain_error &error)
        {
            std::cout << "point inverse: throws (" << error.what() << ")\n";
        }

        std::cout << "\n=== Dual ===\n";
        // The dual X* = X I^-1 with the pseudoscalar I = e0 ^ e1 ^ e2 ^ e3 ^ ei maps a blade of grade g to
        // its orthogonal complement of grade 5 - g. I^2 = -1, so I^-1 = -I and X** = -X.
        const Multivector<double, blades::e0123i> I(Eigen::Matrix<double, 1, 1>(1.0));
        const auto I2 = (I * I).evaluate();
        std::cout << "I * I: " << I2 << "\n";
        log.add("I^2 = -1", (I2 + Multivector<double, blades::scalar>(1.0)).evaluate().maxAbsCoefficient());
        // By hand: e1 I = (e1 _| I) + (e1 ^ I) = -e0 ^ e2 ^ e3 ^ ei, so e1* = -e1 I = e023i.
        const Multivector<double, blades::e1> e1(Eigen::Matrix<double, 1, 1>(1.0));
        const auto e1_dual = e1.dual();
        std::cout << "e1*: " << e1_dual << "\n";
        const Multivector<double, blades::e023i> e023i(Eigen::Matrix<double, 1, 1>(1.0));
        log.add("e1* = e023i", (e1_dual - e023i).evaluate().maxAbsCoefficient());
        const auto a_dual = a.dual();
        std::cout << "a*: " << a_dual << "\n";
        log.add("a** = -a", (a_dual.dual() + a).evaluate().maxAbsCoefficient());
        // Duality exchanges outer product and contraction: (a ^ b)* = a _| b*.
        const auto wedge_dual = wedge.dual();
        std::cout << "(a ^ b)*: " << wedge_dual << "\n";
        log.add("(a ^ b)* = a _| b*", (wedge_dual - leftContraction(a, b.dual())).evaluate().maxAbsCoefficient());

        std::cout << "\n=== Grade selection ===\n";
        // <X>_g keeps the blades of grade g. X.grade<g>() returns a multivector of exactly those blades;
        // selectGrade<g>(expression) does the same lazily on any expression.
        const auto X0 = X.grade<0>();
        const auto X1 = X.grade<1>();
        const auto X2 = X.grade<2>();
        const auto X3 = X.grade<3>();
        std::cout << "<X>_0: " << X0 << "\n";
        std::cout << "<X>_1: " << X1 << "\n";
        std::cout << "<X>_2: " << X2 << "\n";
        std::cout << "<X>_3: " << X3 << "\n";
        log.add("<X>_1 against the coefficients", maxAbsDiff(X1.vector(), Eigen::Vector3d(0.5, -1.0, 0.75)));
        log.add("<X>_2 against the coefficients", maxAbsDiff(X2.vector(), Eigen::Vector3d(0.25, -0.4, 0.3)));
        log.add("<X>_0 + <X>_1 + <X>_2 + <X>_3 = X", (X0 + X1 + X2 + X3 - X).evaluate().maxAbsCoefficient());
        // The grade-2 part of a product of vectors is their outer product.
        const auto ab2 = selectGrade<2>(a * b).evaluate();
        std::cout << "<a * b>_2: " << ab2 << "\n";
        log.add("<a b>_2 against the minors", maxAbsDiff(ab2.vector(), minors));
        // selectBlades keeps an arbitrary set of blades, given as a bitmask (one bit per blade index).
        constexpr BladeMask e12_and_e23 = (1u << blades::e12) | (1u << blades::e23);
        std::cout << "e12 and e23 blades of X: " << selectBlades<e12_and_e23>(X) << "\n";

        std::cout << "\n=== Norm ===\n";
        // The norm is sqrt(|<X ~X>_0|). For a Euclidean vector it is the length, for the bivector a ^ b
        // the area of the parallelogram, |a x b|.
        std::cout << "|a|: " << a.norm() << "\n";
        std::cout << "|a ^ b|: " << wedge.norm() << "\n";
        log.add("|a| against Eigen norm", std::abs(a.norm() - a_coefficients.norm()));
        log.add("|a ^ b| against |a x b|", std::abs(wedge.norm() - a_coefficients.cross(b_coefficients).norm()));
        const Vector3 a_unit = a.normalized();
        std::cout << "a / |a|: " << a_unit << "\n";
        log.add("a / |a| against Eigen normalized", maxAbsDiff(a_unit.vector(), a_coefficients.normalized()));
        // In CGA the squared norm can be zero or negative: a conformal point is null.
        const Point<double> P(1.0, 2.0, 3.0);
        std::cout << "<P ~P>_0 of the point (1, 2, 3): " << P.squaredNorm() << "\n";
        log.add("<P ~P>_0 = 0 for a point", std::abs(P.squaredNorm()));
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    std::cout << "check multivector: max error " << log.max_error << std::endl;
    return log.max_error < 1e-9 ? 0 : 1;
}
