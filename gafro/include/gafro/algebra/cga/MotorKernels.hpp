// Hand-vectorised kernels for the hottest products of the conformal algebra: motor * motor (used by
// Multivector's evaluation through ProductKernel) and the motor-point sandwich (used by Motor::apply).
// Each computes exactly what the term lists compute (the tests compare both with the reference algebra).
#pragma once

#include <gafro/algebra/Expression.hpp>
#include <gafro/algebra/ProductKernels.hpp>

namespace gafro::detail
{
    inline constexpr BladeMask motor_mask = (1u << blades::scalar) | (1u << blades::e12) | (1u << blades::e13) | (1u << blades::e23) |
                                            (1u << blades::e1i) | (1u << blades::e2i) | (1u << blades::e3i) | (1u << blades::e123i);

// The kernels use the vector extensions that GCC (12 and later) and clang share: two doubles are the SSE2
// register every x86-64 has (and a NEON register on 64-bit ARM), so a build without architecture flags gets
// them; four doubles are used where AVX is enabled.
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)
#define GAFRO_VECTOR_KERNELS 1
    /// Two doubles in one 128-bit register.
    using V2 = double __attribute__((vector_size(16)));

    inline V2 load2(const double *p)
    {
        V2 v;
        __builtin_memcpy(&v, p, sizeof(v));
        return v;
    }

    inline void store2(double *p, const V2 &v)
    {
        __builtin_memcpy(p, &v, sizeof(v));
    }

    inline V2 splat2(double a)
    {
        return V2{ a, a };
    }

    /// (v1, v0)
    inline V2 swap2(const V2 &v)
    {
        return __builtin_shufflevector(v, v, 1, 0);
    }

#if defined(__AVX__)
    /// Four doubles in one AVX register.
    using V4 = double __attribute__((vector_size(32)));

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

        GAFRO_ALWAYS_INLINE static void evaluate(const double *a, const double *b, double *out)
        {
            const V4 br = load4(b), bd = load4(b + 4);
            const V4 s1 = { -1.0, 1.0, 1.0, -1.0 }, s2 = { -1.0, -1.0, 1.0, 1.0 }, s3 = { -1.0, 1.0, -1.0, 1.0 };
            const V4 p1r = __builtin_shufflevector(br, br, 1, 0, 3, 2) * s1;
            const V4 p2r = __builtin_shufflevector(br, br, 2, 3, 0, 1) * s2;
            const V4 p3r = __builtin_shufflevector(br, br, 3, 2, 1, 0) * s3;
            const V4 p1d = __builtin_shufflevector(bd, bd, 1, 0, 3, 2) * s1;
            const V4 p2d = __builtin_shufflevector(bd, bd, 2, 3, 0, 1) * s2;
            const V4 p3d = __builtin_shufflevector(bd, bd, 3, 2, 1, 0) * s3;
            const auto at = [](double x) { return V4{ x, x, x, x }; };
            const V4 r = (at(a[0]) * br + at(a[1]) * p1r) + (at(a[2]) * p2r + at(a[3]) * p3r);
            const V4 d = ((at(a[0]) * bd - at(a[1]) * p1d) + (at(a[3]) * p3d - at(a[2]) * p2d)) +
                         ((at(a[4]) * br + at(a[5]) * p1r) + (at(a[6]) * p2r + at(a[7]) * p3r));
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
            return __builtin_shufflevector(v, v, 0, 2, 3, 1);
        }

        GAFRO_ALWAYS_INLINE static void evaluate(const double *m, const double *p, double *out)
        {
            const V4 br = load4(m), bd = load4(m + 4);
            const double s = m[0], w = p[0];
            const V4 y = load4(p);  // (w, y1, y2, y3): q's first lane is zero, so w drops out of the cross products
            const V4 q = __builtin_shufflevector(br, br, 0, 3, 2, 1) * V4{ 0.0, -1.0, 1.0, -1.0 };
            const V4 q_yzx = yzx(q);
            const V4 c = yzx(q * yzx(y) - q_yzx * y) * 2.0;
            const V4 r = y + s * c + yzx(q * yzx(c) - q_yzx * c);
            const V4 u0 = __builtin_shufflevector(bd, bd, 3, 0, 1, 2);
            const V4 u1 = __builtin_shufflevector(bd, bd, 0, 1, 0, 3) * V4{ 0.0, 1.0, -1.0, 1.0 };
            const V4 u2 = __builtin_shufflevector(bd, bd, 0, 2, 3, 0) * V4{ 0.0, 1.0, -1.0, -1.0 };
            const V4 u3 = __builtin_shufflevector(bd, bd, 0, 3, 2, 1) * V4{ 0.0, 1.0, 1.0, -1.0 };
            const V4 t = ((s * u0 + m[1] * u1) + (m[2] * u2 + m[3] * u3)) * V4{ 0.0, -2.0, -2.0, -2.0 };
            const V4 position = r + w * t;  // lane 0: w, since c and t vanish there
            const V4 z = (r + (0.5 * w) * t) * t;
            __builtin_memcpy(out, &position, sizeof(position));
            out[4] = p[4] + ((z[1] + z[2]) + z[3]);
        }
    };
#else
    /// Motor * motor in double precision, two lanes at a time. The signed permutations above act on the halves
    /// lo = (v0, v1), hi = (v2, v3) of a 4-vector as P1: (S sw(lo), -S sw(hi)), P2: (-hi, lo), P3: (S sw(hi),
    /// S sw(lo)) for S = (-1, 1) and sw the swap of a pair, so that c0 v + c1 P1 v + c2 P2 v + c3 P3 v is
    ///   lo' = c0 lo - c2 hi + S (c1 sw(lo) + c3 sw(hi)),   hi' = c0 hi + c2 lo + S (c3 sw(lo) - c1 sw(hi)):
    /// 24 two-wide products instead of 48 scalar ones (the same multiplications, two at a time), with one sign
    /// flip per half.
    template <>
    struct ProductKernel<ProductKind::geometric, motor_mask, motor_mask, double>
    {
        static constexpr bool available = true;

        GAFRO_ALWAYS_INLINE static void evaluate(const double *a, const double *b, double *out)
        {
            const V2 lo = load2(b), hi = load2(b + 2), dlo = load2(b + 4), dhi = load2(b + 6);
            const V2 slo = swap2(lo), shi = swap2(hi), sdlo = swap2(dlo), sdhi = swap2(dhi);
            const V2 a0 = splat2(a[0]), a1 = splat2(a[1]), a2 = splat2(a[2]), a3 = splat2(a[3]);
            const V2 a4 = splat2(a[4]), a5 = splat2(a[5]), a6 = splat2(a[6]), a7 = splat2(a[7]);
            const V2 sign = { -1.0, 1.0 };
            store2(out, (a0 * lo - a2 * hi) + sign * (a1 * slo + a3 * shi));
            store2(out + 2, (a0 * hi + a2 * lo) + sign * (a3 * slo - a1 * shi));
            store2(out + 4, ((a0 * dlo + a2 * dhi) + (a4 * lo - a6 * hi)) + sign * ((a3 * sdhi - a1 * sdlo) + (a5 * slo + a7 * shi)));
            store2(out + 6, ((a0 * dhi - a2 * dlo) + (a4 * hi + a6 * lo)) + sign * ((a3 * sdlo + a1 * sdhi) + (a7 * slo - a5 * shi)));
        }
    };
#endif
#endif

}  // namespace gafro::detail
