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
    /// Four doubles in one AVX register, and index vectors for their shuffles.
    using V4 = double __attribute__((vector_size(32)));
    using I4 = long long __attribute__((vector_size(32)));

    /// An unaligned load of four doubles.
    inline V4 load4(const double *p)
    {
        V4 v;
        __builtin_memcpy(&v, p, sizeof(v));
        return v;
    }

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

        static void evaluate(const double *a, const double *b, double *out)
        {
            const V4 br = load4(b), bd = load4(b + 4);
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

    /// The sandwich M P ~M of a unit motor m = (s, e12, e13, e23, e1i, e2i, e3i, e123i) and a point
    /// p = (w, y1, y2, y3, h) = w e0 + y + h ei, in double precision with AVX. The lanes are the point's own
    /// first four, (w, x, y, z), so that the result leaves in one 4-wide store (a copy that reads back
    /// several narrower stores stalls store forwarding). With the rotor's quaternion vector
    /// q = (0, -e23, e13, -e12): c = 2 q x y, y' = y + s c + q x c; the translation
    /// t = -2 (s u + e12 (u2, -u1, u0) + e13 (u3, -u0, -u1) + e23 (u0, u3, -u2)) for u = (e1i, e2i, e3i, e123i);
    /// then out = (w, y' + w t, h + (y' + w t / 2) . t). Cross products as (a b_yzx - a_yzx b)_yzx.
    struct MotorPointSandwichKernel
    {
        static V4 yzx(const V4 &v)
        {
            return __builtin_shuffle(v, I4{ 0, 2, 3, 1 });
        }

        static void evaluate(const double *m, const double *p, double *out)
        {
            const V4 br = load4(m), bd = load4(m + 4);
            const double s = m[0], w = p[0];
            const V4 y = load4(p);  // (w, y1, y2, y3): q's first lane is zero, so w drops out of the cross products
            const V4 q = __builtin_shuffle(br, I4{ 0, 3, 2, 1 }) * V4{ 0.0, -1.0, 1.0, -1.0 };
            const V4 q_yzx = yzx(q);
            const V4 c = yzx(q * yzx(y) - q_yzx * y) * 2.0;
            const V4 r = y + s * c + yzx(q * yzx(c) - q_yzx * c);
            const V4 u0 = __builtin_shuffle(bd, I4{ 3, 0, 1, 2 });
            const V4 u1 = __builtin_shuffle(bd, I4{ 0, 1, 0, 3 }) * V4{ 0.0, 1.0, -1.0, 1.0 };
            const V4 u2 = __builtin_shuffle(bd, I4{ 0, 2, 3, 0 }) * V4{ 0.0, 1.0, -1.0, -1.0 };
            const V4 u3 = __builtin_shuffle(bd, I4{ 0, 3, 2, 1 }) * V4{ 0.0, 1.0, 1.0, -1.0 };
            const V4 t = ((s * u0 + m[1] * u1) + (m[2] * u2 + m[3] * u3)) * V4{ 0.0, -2.0, -2.0, -2.0 };
            const V4 position = r + w * t;  // lane 0: w, since c and t vanish there
            const V4 z = (r + (0.5 * w) * t) * t;
            __builtin_memcpy(out, &position, sizeof(position));
            out[4] = p[4] + ((z[1] + z[2]) + z[3]);
        }
    };
#endif

}  // namespace gafro::detail
