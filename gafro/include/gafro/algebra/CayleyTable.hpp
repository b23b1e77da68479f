// Product tables of conformal geometric algebra, computed at compile time from the metric.
//
// Nothing here is typed in: the geometric product of two basis blades is derived from the bilinear
// form of the null basis by the recursion
//     e_a ^ A' = e_a A' - e_a _| A'      (e_a the lowest vector of the blade A = e_a ^ A')
//     A B      = e_a (A' B) - (e_a _| A') B
// together with the product of a basis vector and a blade, e_v B = e_v _| B + e_v ^ B. This works for
// any symmetric bilinear form, so the non-orthogonal pair e0, ei needs no change of basis.
//
// The outer, inner and contraction tables keep the grade parts of the geometric product of two blades
// of grades r and s that the product is defined by:
//   outer product            A ^ B : grade r + s
//   inner product            A | B : grade |r - s|   (the "fat dot" product: for a scalar operand it is
//                                                      the scalar multiple, unlike Hestenes' product)
//   left contraction     A _| B    : grade s - r, zero when r > s
//   right contraction    A |_ B    : grade r - s, zero when s > r
//   scalar product           A * B : grade 0
#pragma once

#include <array>
#include <gafro/algebra/Blades.hpp>

namespace gafro::detail
{
    /// Bilinear form of the null basis vectors, by bit position (0 = e0, 1..3 = e1..e3, 4 = ei).
    constexpr double metric(int a, int b)
    {
        if (a == b)
        {
            return (a >= 1 && a <= 3) ? 1.0 : 0.0;
        }
        if ((a == 0 && b == 4) || (a == 4 && b == 0))
        {
            return -1.0;
        }
        return 0.0;
    }

    inline constexpr int max_terms_per_blade_product = 4;

    /// A short list of (blade, coefficient) terms: the product of two basis blades has at most a few.
    struct BladeProduct
    {
        int size = 0;
        std::array<int, max_terms_per_blade_product> blade{};
        std::array<double, max_terms_per_blade_product> coefficient{};
        bool overflow = false;

        constexpr void add(int b, double c)
        {
            for (int k = 0; k < size; ++k)
            {
                if (blade[k] == b)
                {
                    coefficient[k] += c;
                    if (coefficient[k] == 0.0)
                    {
                        for (int j = k + 1; j < size; ++j)
                        {
                            blade[j - 1] = blade[j];
                            coefficient[j - 1] = coefficient[j];
                        }
                        --size;
                    }
                    return;
                }
            }
            if (size == max_terms_per_blade_product)
            {
                overflow = true;
                return;
            }
            blade[size] = b;
            coefficient[size] = c;
            ++size;
        }
    };

    /// Adds c * (e_v ^ B) for a basis vector (bit position v) and a basis blade mask B.
    constexpr void addWedge(int v, unsigned b, double c, BladeProduct &out)
    {
        if (b & (1u << v))
        {
            return;
        }
        const int lower = std::popcount(b & ((1u << v) - 1u));
        out.add(static_cast<int>(b | (1u << v)), (lower % 2 == 0) ? c : -c);
    }

    /// Adds c * (e_v _| B), with e_v _| B = sum_k (-1)^k g(v, b_k) B without b_k (b_k ascending).
    constexpr void addContraction(int v, unsigned b, double c, BladeProduct &out)
    {
        int k = 0;
        for (int u = 0; u < 5; ++u)
        {
            if (b & (1u << u))
            {
                const double g = metric(v, u);
                if (g != 0.0)
                {
                    out.add(static_cast<int>(b & ~(1u << u)), ((k % 2 == 0) ? 1.0 : -1.0) * g * c);
                }
                ++k;
            }
        }
    }

    struct GeometricTable
    {
        std::array<BladeProduct, blades::count * blades::count> entries{};
        bool overflow = false;
    };

    /// Fills the table in ascending order of the left blade a = e_v ^ rest, so that the products
    /// rest * b and (e_v _| rest) * b it is built from are already known.
    constexpr GeometricTable makeGeometricTable()
    {
        GeometricTable t;
        for (unsigned b = 0; b < blades::count; ++b)
        {
            t.entries[b].add(static_cast<int>(b), 1.0);
        }
        for (unsigned a = 1; a < blades::count; ++a)
        {
            const int v = std::countr_zero(a);
            const unsigned rest = a & ~(1u << v);
            BladeProduct contraction;
            addContraction(v, rest, 1.0, contraction);
            for (unsigned b = 0; b < blades::count; ++b)
            {
                BladeProduct &out = t.entries[a * blades::count + b];
                const BladeProduct &inner = t.entries[rest * blades::count + b];
                for (int k = 0; k < inner.size; ++k)
                {
                    addContraction(v, static_cast<unsigned>(inner.blade[k]), inner.coefficient[k], out);
                    addWedge(v, static_cast<unsigned>(inner.blade[k]), inner.coefficient[k], out);
                }
                for (int j = 0; j < contraction.size; ++j)
                {
                    const BladeProduct &term = t.entries[contraction.blade[j] * blades::count + b];
                    for (int k = 0; k < term.size; ++k)
                    {
                        out.add(term.blade[k], -contraction.coefficient[j] * term.coefficient[k]);
                    }
                }
                t.overflow = t.overflow || out.overflow;
            }
        }
        return t;
    }

    inline constexpr GeometricTable geometric_table = makeGeometricTable();

    static_assert(!geometric_table.overflow, "a product of two basis blades has more terms than max_terms_per_blade_product");

    enum class ProductKind
    {
        geometric,
        outer,
        inner,
        left_contraction,
        right_contraction,
        scalar
    };

    constexpr bool keepsGrade(ProductKind kind, int r, int s, int g)
    {
        switch (kind)
        {
            case ProductKind::geometric:
                return true;
            case ProductKind::outer:
                return g == r + s;
            case ProductKind::inner:
                return g == (r > s ? r - s : s - r);
            case ProductKind::left_contraction:
                return s >= r && g == s - r;
            case ProductKind::right_contraction:
                return r >= s && g == r - s;
            case ProductKind::scalar:
                return g == 0;
        }
        return false;
    }

    struct ProductTable
    {
        std::array<BladeProduct, blades::count * blades::count> entries{};

        constexpr const BladeProduct &operator()(int a, int b) const
        {
            return entries[a * blades::count + b];
        }
    };

    constexpr ProductTable makeProductTable(ProductKind kind)
    {
        ProductTable table;
        for (int a = 0; a < blades::count; ++a)
        {
            for (int b = 0; b < blades::count; ++b)
            {
                const BladeProduct &p = geometric_table.entries[a * blades::count + b];
                for (int k = 0; k < p.size; ++k)
                {
                    if (keepsGrade(kind, grade(a), grade(b), grade(p.blade[k])))
                    {
                        table.entries[a * blades::count + b].add(p.blade[k], p.coefficient[k]);
                    }
                }
            }
        }
        return table;
    }

    template <ProductKind kind>
    inline constexpr ProductTable product_table = makeProductTable(kind);

    /// Sign of the reverse of a blade of grade g: (-1)^(g(g-1)/2).
    constexpr double reverseSign(int blade)
    {
        const int g = grade(blade);
        return ((g * (g - 1) / 2) % 2 == 0) ? 1.0 : -1.0;
    }

    /// Sign of the grade involution of a blade of grade g: (-1)^g.
    constexpr double involutionSign(int blade)
    {
        return (grade(blade) % 2 == 0) ? 1.0 : -1.0;
    }

}  // namespace gafro::detail
