// Tutorial 1: multivectors and their products.
//
// gafro works in the conformal geometric algebra G(4,1) of Euclidean space. Its 32 basis blades are outer
// products of five basis vectors: e0 (the origin), e1, e2, e3 (the Euclidean directions) and ei (the point
// at infinity), with e1.e1 = e2.e2 = e3.e3 = 1, e0.ei = -1 and e0.e0 = ei.ei = 0.
// A Multivector<T, blades...> stores only the blades it is declared with. Products are lazy expressions:
// computed when assigned to a multivector (or evaluate()d), with their blades known at compile time.
#include "example_support.hpp"

#include <gafro/gafro.hpp>

#include <iostream>
#include <stdexcept>

using namespace gafro;
using examples::str;

int main()
{
    // Three Euclidean vectors: the template arguments name the blades, the Eigen vector holds their coefficients.
    using Vector3 = Multivector<double, blades::e1, blades::e2, blades::e3>;
    const Vector3 a(Eigen::Vector3d(1.0, 2.0, 0.0)), b(Eigen::Vector3d(0.0, 1.0, 3.0)), c(Eigen::Vector3d(1.0, 0.0, 1.0));
    std::cout << "a = " << str(a) << ",  b = " << str(b) << ",  c = " << str(c) << "\n";
    std::cout << "a + b = " << str(a + b) << "\n";

    // The outer product: a ^ b is the oriented plane of a and b (its coefficients are the 2x2 minors);
    // it is antisymmetric, and three vectors give their volume det[a b c] times e123.
    std::cout << "\nouter product\n";
    std::cout << "  a ^ b = " << str(a ^ b) << "\n";
    std::cout << "  b ^ a = " << str(b ^ a) << "\n";
    std::cout << "  a ^ b ^ c = " << str(a ^ b ^ c) << "\n";

    // The inner product: for vectors, the metric. The null vectors e0 and ei are not orthonormal.
    const Multivector<double, blades::e0> e0(Eigen::Matrix<double, 1, 1>(1.0));
    const Multivector<double, blades::ei> ei(Eigen::Matrix<double, 1, 1>(1.0));
    std::cout << "\ninner product\n";
    std::cout << "  a | b = " << str(a | b) << "\n";
    std::cout << "  e0 | ei = " << str(e0 | ei) << ",  e0 | e0 = " << str(e0 | e0) << ",  ei | ei = " << str(ei | ei) << "\n";
    // The left contraction lowers the grade: c _| (a ^ b) = (c.a) b - (c.b) a.
    std::cout << "  c _| (a ^ b) = " << str(leftContraction(c, a ^ b)) << "\n";

    // The geometric product of two vectors is the inner plus the outer product: a scalar and a bivector.
    std::cout << "\ngeometric product\n";
    std::cout << "  a * b = " << str(a * b) << "\n";
    std::cout << "  a * a = " << str(a * a) << "   (|a|^2)\n";

    // A general multivector: a scalar, vector, bivector and trivector part.
    using General = Multivector<double, blades::scalar, blades::e1, blades::e2, blades::e12, blades::e3, blades::e13, blades::e23, blades::e123>;
    const General X((General::Parameters() << 2.0, 0.5, -1.0, 0.25, 0.75, -0.5, 0.25, 0.5).finished());
    std::cout << "\nX = " << str(X) << "\n";
    // The grade parts of X; they sum to X.
    std::cout << "  <X>_0 = " << str(X.grade<0>()) << ",  <X>_1 = " << str(X.grade<1>()) << "\n";
    std::cout << "  <X>_2 = " << str(X.grade<2>()) << ",  <X>_3 = " << str(X.grade<3>()) << "\n";
    // The reverse flips the sign of the grades 2 and 3: (-1)^(g(g-1)/2).
    std::cout << "  ~X = " << str(X.reverse()) << "\n";
    // The inverse: X * X^-1 = 1 (a vector's is a / |a|^2; a general multivector's solves a linear system).
    std::cout << "  X^-1 = " << str(X.inverse()) << "\n";
    std::cout << "  X * X^-1 = " << str(X * X.inverse()) << "\n";
    std::cout << "  a^-1 = " << str(a.inverse()) << "\n";
    // A conformal point is a null vector (P . P = 0): it has no inverse.
    try
    {
        (void)Point<double>(1.0, 2.0, 3.0).inverse();
    }
    catch (const std::domain_error &)
    {
        std::cout << "  Point(1, 2, 3).inverse() throws std::domain_error: a point is null\n";
    }

    // The dual X* = X I^-1 with the pseudoscalar I = e0123i, I^2 = -1: grade g becomes grade 5 - g.
    const Multivector<double, blades::e0123i> I(Eigen::Matrix<double, 1, 1>(1.0));
    std::cout << "\ndual\n";
    std::cout << "  I * I = " << str(I * I) << "\n";
    std::cout << "  e1* = " << str(Multivector<double, blades::e1>(Eigen::Matrix<double, 1, 1>(1.0)).dual()) << "\n";
    std::cout << "  (a ^ b)* = " << str((a ^ b).evaluate().dual()) << "\n";

    // The norm sqrt(|<X ~X>_0|): a vector's length, the area |a x b| of a ^ b; zero for a point.
    std::cout << "\nnorm\n";
    std::cout << "  |a| = " << str(a.norm()) << ",  |a ^ b| = " << str((a ^ b).evaluate().norm()) << "\n";
    std::cout << "  <P ~P>_0 of Point(1, 2, 3) = " << str(Point<double>(1.0, 2.0, 3.0).squaredNorm()) << "\n";
    return 0;
}
