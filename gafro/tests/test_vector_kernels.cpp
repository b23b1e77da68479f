// The hand-vectorised kernels (cga/MotorKernels.hpp) against the per-blade term lists they replace. This
// file is compiled twice: without architecture flags (the two-lane kernels every x86-64 build takes) and with
// the host's vector instructions (the four-lane AVX kernels where the host has AVX).
#include "test_support.hpp"

#include <gafro/algebra/cga/MotorKernels.hpp>

using namespace gafro;
using gafro::test::Random;

namespace
{
    using Full = Multivector<double, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
                             26, 27, 28, 29, 30, 31>;
}  // namespace

TEST(VectorKernels, AreTakenWhereTheHostHasThem)
{
    // GCC 12 and later and clang have the shared vector built-ins; the two-lane kernels then need nothing
    // beyond the x86-64 baseline, so a build without architecture flags must take them.
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)
#if !defined(GAFRO_VECTOR_KERNELS)
    FAIL() << "GAFRO_VECTOR_KERNELS is not defined although the compiler has the vector built-ins";
#endif
    EXPECT_TRUE((detail::ProductKernel<detail::ProductKind::geometric, detail::motor_mask, detail::motor_mask, double>::available));
#else
    GTEST_SKIP() << "this compiler lacks __builtin_shufflevector: the per-blade term lists are the only path";
#endif
}

TEST(VectorKernels, MotorProductAgreesWithTheTermLists)
{
    Random random(11);
    for (int k = 0; k < gafro::test::samples; ++k)
    {
        Motor<double> a, b;
        for (int i = 0; i < 8; ++i)
        {
            a.vector()(i) = random.uniform(-2.0, 2.0);
            b.vector()(i) = random.uniform(-2.0, 2.0);
        }
        const Motor<double> kernel = a * b;
        const Full terms = Full(a) * Full(b);  // dense operands: no kernel applies
        for (int i = 0; i < 8; ++i)
        {
            ASSERT_NEAR(kernel.vector()(i), terms.vector()(Motor<double>::bladeList()[i]), 1e-13) << "sample " << k << " blade " << i;
        }
    }
}

TEST(VectorKernels, MotorApplyToPointAgreesWithTheSandwichAndTheIsometry)
{
    Random random(12);
    for (int k = 0; k < gafro::test::samples; ++k)
    {
        const Eigen::Isometry3d iso = random.isometry();
        const Motor<double> m(iso);
        const Eigen::Vector3d x = random.vector(3.0);
        const double weight = random.uniform(0.5, 2.0);
        Point<double> p(x);
        p *= weight;
        const Point<double> kernel = m.apply(p);
        const Full terms = Full(m) * Full(p) * Full(m.reverse());
        for (int i = 0; i < 5; ++i)
        {
            ASSERT_NEAR(kernel.vector()(i), terms.vector()(Point<double>::bladeList()[i]), 1e-11) << "sample " << k << " blade " << i;
        }
        ASSERT_LT((kernel.getEuclideanPoint() - iso * x).norm(), 1e-12) << "sample " << k;
    }
}
