// Hand-vectorised kernels for the hottest products, used by Multivector's evaluation instead of the
// per-blade term lists when both operands are stored multivectors of the kernel's blades. Each kernel
// computes exactly what the term lists compute (the tests compare both with the reference algebra).
#pragma once

#include <gafro/algebra/Blades.hpp>
#include <gafro/algebra/CayleyTable.hpp>

namespace gafro::detail
{
    /// No kernel: products are evaluated blade by blade from their term lists.
    template <ProductKind kind, BladeMask lhs, BladeMask rhs, class T>
    struct ProductKernel
    {
        static constexpr bool available = false;
    };

    inline constexpr BladeMask motor_mask = (1u << blades::scalar) | (1u << blades::e12) | (1u << blades::e13) | (1u << blades::e23) |
                                            (1u << blades::e1i) | (1u << blades::e2i) | (1u << blades::e3i) | (1u << blades::e123i);

#if defined(__GNUC__) && !defined(__clang__) && defined(__AVX__)
    /// Motor * motor in double precision. With a = (r, d), r = (s, e12, e13, e23), d = (e1i, e2i, e3i, e123i):
    ///   r' = a0 Br + a1 P1(Br) + a2 P2(Br) + a3 P3(Br)
    ///   d' = a0 Bd - a1 P1(Bd) - a2 P2(Bd) + a3 P3(Bd) + a4 Br + a5 P1(Br) + a6 P2(Br) + a7 P3(Br)
    /// with the signed permutations P1 v = (-v1, v0, v3, -v2), P2 v = (-v2, -v3, v0, v1), P3 v = (-v3, v2, -v1, v0):
    /// twelve 4-wide multiply-adds instead of 48 scalar products. Only where AVX is enabled: 32-byte vector
    /// values have another calling convention without it.
    template <>
    struct ProductKernel<ProductKind::geometric, motor_mask, motor_mask, double>
    {
        static constexpr bool available = true;

        using V4 = double __attribute__((vector_size(32)));
        using I4 = long long __attribute__((vector_size(32)));

        static V4 load(const double *p)
        {
            V4 v;
            __builtin_memcpy(&v, p, sizeof(v));
            return v;
        }

        static void evaluate(const double *a, const double *b, double *out)
        {
            const V4 br = load(b), bd = load(b + 4);
            const V4 s1 = { -1.0, 1.0, 1.0, -1.0 }, s2 = { -1.0, -1.0, 1.0, 1.0 }, s3 = { -1.0, 1.0, -1.0, 1.0 };
            const V4 p1r = __builtin_shuffle(br, I4{ 1, 0, 3, 2 }) * s1;
            const V4 p2r = __builtin_shuffle(br, I4{ 2, 3, 0, 1 }) * s2;
            const V4 p3r = __builtin_shuffle(br, I4{ 3, 2, 1, 0 }) * s3;
            const V4 p1d = __builtin_shuffle(bd, I4{ 1, 0, 3, 2 }) * s1;
            const V4 p2d = __builtin_shuffle(bd, I4{ 2, 3, 0, 1 }) * s2;
            const V4 p3d = __builtin_shuffle(bd, I4{ 3, 2, 1, 0 }) * s3;
            const V4 r = (a[0] * br + a[1] * p1r) + (a[2] * p2r + a[3] * p3r);
            const V4 d = ((a[0] * bd - a[1] * p1d) + (a[3] * p3d - a[2] * p2d)) + ((a[4] * br + a[5] * p1r) + (a[6] * p2r + a[7] * p3r));
            __builtin_memcpy(out, &r, sizeof(r));
            __builtin_memcpy(out + 4, &d, sizeof(d));
        }
    };
#endif

}  // namespace gafro::detail
