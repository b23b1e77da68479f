// The brute-force reference algebra of the tests: dense 32-component multivectors and their products computed
// without any table or code of the library.
//
// The reference works in the orthonormal basis e1, e2, e3, e+, e- (e+^2 = 1, e-^2 = -1), where the geometric
// product of basis blades is the classic bitmask rule: the XOR of the masks, the sign of the reordering, and the
// metric signs of the shared vectors. The null basis enters only through e0 = (e- - e+) / 2 and ei = e- + e+.
// Dense multivectors are in the null basis, indexed by blade bitmask (e0 = 1, e1 = 2, e2 = 4, e3 = 8, ei = 16).
#pragma once

#include <Eigen/Dense>
#include <bit>
#include <gafro/gafro.hpp>

namespace gafro::test::reference
{
    using Dense = Eigen::Matrix<double, 32, 1>;

    // Orthonormal basis bits: 0 = e1, 1 = e2, 2 = e3, 3 = e+, 4 = e-.
    inline double orthonormalSquare(int bit)
    {
        return bit == 4 ? -1.0 : 1.0;
    }

    // Sign of reordering the product of two ascending bitmask blades into ascending order.
    inline double reorderingSign(unsigned a, unsigned b)
    {
        int swaps = 0;
        a >>= 1;
        while (a != 0)
        {
            swaps += std::popcount(a & b);
            a >>= 1;
        }
        return (swaps % 2 == 0) ? 1.0 : -1.0;
    }

    inline Dense referenceProduct(const Dense &x, const Dense &y, int kind)  // kind: 0 geometric, 1 outer, 2 inner, 3 left, 4 right
    {
        Dense out = Dense::Zero();
        for (unsigned a = 0; a < 32; ++a)
        {
            for (unsigned b = 0; b < 32; ++b)
            {
                if (x(a) == 0.0 || y(b) == 0.0)
                {
                    continue;
                }
                double s = reorderingSign(a, b);
                for (int bit = 0; bit < 5; ++bit)
                {
                    if ((a & b) & (1u << bit))
                    {
                        s *= orthonormalSquare(bit);
                    }
                }
                const unsigned k = a ^ b;
                const int r = std::popcount(a), t = std::popcount(b), g = std::popcount(k);
                bool keep = true;
                switch (kind)
                {
                    case 1:
                        keep = g == r + t;
                        break;
                    case 2:
                        keep = g == std::abs(r - t);
                        break;
                    case 3:
                        keep = t >= r && g == t - r;
                        break;
                    case 4:
                        keep = r >= t && g == r - t;
                        break;
                    default:
                        break;
                }
                if (keep)
                {
                    out(k) += s * x(a) * y(b);
                }
            }
        }
        return out;
    }

    // Null basis vector (bit 0 = e0, 1..3 = e1..e3, 4 = ei) in the orthonormal basis.
    inline Dense nullVector(int bit)
    {
        Dense v = Dense::Zero();
        switch (bit)
        {
            case 0:
                v(1u << 4) = 0.5;
                v(1u << 3) = -0.5;
                break;
            case 4:
                v(1u << 4) = 1.0;
                v(1u << 3) = 1.0;
                break;
            default:
                v(1u << (bit - 1)) = 1.0;
        }
        return v;
    }

    struct BasisChange
    {
        Eigen::Matrix<double, 32, 32> to_orthonormal;  // column m: the null blade m
        Eigen::Matrix<double, 32, 32> to_null;

        BasisChange()
        {
            for (unsigned m = 0; m < 32; ++m)
            {
                Dense blade = Dense::Zero();
                blade(0) = 1.0;
                for (int bit = 0; bit < 5; ++bit)
                {
                    if (m & (1u << bit))
                    {
                        blade = referenceProduct(blade, nullVector(bit), 1);
                    }
                }
                to_orthonormal.col(m) = blade;
            }
            to_null = to_orthonormal.fullPivLu().inverse();
            // The entries are dyadic rationals; rounding removes the LU's rounding residue, and the test
            // ReferenceAlgebra.BasisChangeIsExact proves the rounded matrix is the exact inverse.
            to_null = (to_null * 64.0).array().round().matrix() / 64.0;
        }
    };

    inline const BasisChange &basis()
    {
        static const BasisChange b;
        return b;
    }

    inline Dense referenceNullProduct(const Dense &x, const Dense &y, int kind)
    {
        return basis().to_null * referenceProduct(basis().to_orthonormal * x, basis().to_orthonormal * y, kind);
    }

    using Full = gafro::MultivectorFromMask<double, 0xFFFFFFFFu>;

    inline Full fromDense(const Dense &d)
    {
        return Full(d);
    }

    inline Dense toDense(const Full &f)
    {
        return f.vector();
    }

    template <class E>
    Dense denseOf(const E &expression)
    {
        return toDense(Full(expression));
    }

    /// The blade b times value.
    inline Dense referenceBlade(int b, double value = 1.0)
    {
        Dense x = Dense::Zero();
        x(b) = value;
        return x;
    }

    /// The conformal point of x from its definition, e0 + x + 0.5 |x|^2 ei.
    inline Dense referencePoint(const Eigen::Vector3d &x)
    {
        Dense v = Dense::Zero();
        v(1) = 1.0;
        v(2) = x.x();
        v(4) = x.y();
        v(8) = x.z();
        v(16) = 0.5 * x.squaredNorm();
        return v;
    }

    inline Dense referenceOuter(const Dense &x, const Dense &y)
    {
        return referenceNullProduct(x, y, 1);
    }

    inline Dense referenceGeometric(const Dense &x, const Dense &y)
    {
        return referenceNullProduct(x, y, 0);
    }
}  // namespace gafro::test::reference
