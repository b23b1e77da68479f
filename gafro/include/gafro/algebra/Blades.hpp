// Basis blades of conformal geometric algebra G(4,1) in the null basis {e0, e1, e2, e3, ei}.
//
// A basis blade is identified by a bitmask of the basis vectors it contains:
//   e0 = 1, e1 = 2, e2 = 4, e3 = 8, ei = 16.
// The blade with mask m is the outer product of its vectors in ascending bit order, e.g.
// e02i = e0 ^ e2 ^ ei. The metric is e1.e1 = e2.e2 = e3.e3 = 1, e0.ei = ei.e0 = -1 and
// e0.e0 = ei.ei = 0 (e0 is the origin, ei the point at infinity).
#pragma once

#include <array>
#include <bit>
#include <string>

namespace gafro
{
    namespace blades
    {
        inline constexpr int scalar = 0;
        inline constexpr int e0 = 1;
        inline constexpr int e1 = 2;
        inline constexpr int e2 = 4;
        inline constexpr int e3 = 8;
        inline constexpr int ei = 16;

        inline constexpr int e01 = e0 | e1;
        inline constexpr int e02 = e0 | e2;
        inline constexpr int e12 = e1 | e2;
        inline constexpr int e03 = e0 | e3;
        inline constexpr int e13 = e1 | e3;
        inline constexpr int e23 = e2 | e3;
        inline constexpr int e0i = e0 | ei;
        inline constexpr int e1i = e1 | ei;
        inline constexpr int e2i = e2 | ei;
        inline constexpr int e3i = e3 | ei;

        inline constexpr int e012 = e0 | e1 | e2;
        inline constexpr int e013 = e0 | e1 | e3;
        inline constexpr int e023 = e0 | e2 | e3;
        inline constexpr int e123 = e1 | e2 | e3;
        inline constexpr int e01i = e0 | e1 | ei;
        inline constexpr int e02i = e0 | e2 | ei;
        inline constexpr int e12i = e1 | e2 | ei;
        inline constexpr int e03i = e0 | e3 | ei;
        inline constexpr int e13i = e1 | e3 | ei;
        inline constexpr int e23i = e2 | e3 | ei;

        inline constexpr int e0123 = e0 | e1 | e2 | e3;
        inline constexpr int e012i = e0 | e1 | e2 | ei;
        inline constexpr int e013i = e0 | e1 | e3 | ei;
        inline constexpr int e023i = e0 | e2 | e3 | ei;
        inline constexpr int e123i = e1 | e2 | e3 | ei;

        inline constexpr int e0123i = e0 | e1 | e2 | e3 | ei;

        inline constexpr int count = 32;
    }  // namespace blades

    /// A set of blades, one bit per blade index (bit b set = blade b present).
    using BladeMask = unsigned;

    /// Grade of a basis blade: the number of basis vectors it contains.
    constexpr int grade(int blade)
    {
        return std::popcount(static_cast<unsigned>(blade));
    }

    constexpr bool isBlade(int blade)
    {
        return blade >= 0 && blade < blades::count;
    }

    /// All blades of one grade, as a mask.
    constexpr BladeMask gradeMask(int g)
    {
        BladeMask m = 0;
        for (int b = 0; b < blades::count; ++b)
        {
            if (grade(b) == g)
            {
                m |= 1u << b;
            }
        }
        return m;
    }

    /// The name of a blade as used in gafro::blades ("scalar", "e0", "e12", "e0123i", ...).
    inline std::string bladeName(int blade)
    {
        if (blade == 0)
        {
            return "scalar";
        }
        static constexpr std::array<const char *, 5> names = { "0", "1", "2", "3", "i" };
        std::string s = "e";
        for (int v = 0; v < 5; ++v)
        {
            if (blade & (1 << v))
            {
                s += names[v];
            }
        }
        return s;
    }

}  // namespace gafro
