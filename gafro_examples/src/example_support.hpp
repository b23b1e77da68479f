// What the tutorial programs share: numbers, vectors, matrices and multivectors printed the same way.
// Numbers have at most four decimals with trailing zeros dropped, and whatever rounds to zero prints as 0:
// never as -0, nor as the 1e-17 that rounding leaves where an exact computation gives zero.
#pragma once

#include <gafro/gafro.hpp>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

namespace examples
{
    /// x with four decimals, trailing zeros dropped ("0.5", "-1.2346", "3", "0").
    inline std::string str(double x)
    {
        if (!std::isfinite(x))
        {
            return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
        }
        char text[64];
        std::snprintf(text, sizeof text, "%.4f", std::abs(x) < 5e-5 ? 0.0 : x);
        std::string s = text;
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.')
        {
            s.pop_back();
        }
        return s;
    }

    /// A vector as (x, y, z); a matrix one row per line, each line indented by two spaces.
    template <class D>
    std::string str(const Eigen::MatrixBase<D> &m)
    {
        std::string s;
        if (m.rows() == 1 || m.cols() == 1)
        {
            for (Eigen::Index k = 0; k < m.size(); ++k)
            {
                s += (k == 0 ? "(" : ", ") + str(double(m(k)));
            }
            return s + ")";
        }
        for (Eigen::Index r = 0; r < m.rows(); ++r)
        {
            s += "  ";
            for (Eigen::Index c = 0; c < m.cols(); ++c)
            {
                const std::string entry = str(double(m(r, c)));
                s += std::string(entry.size() < 9 ? 9 - entry.size() : 1, ' ') + entry;
            }
            s += r + 1 < m.rows() ? "\n" : "";
        }
        return s;
    }

    /// A multivector as the sum of its nonzero terms ("1 e0 + 0.5 e1 - 2 ei"); an expression is evaluated first.
    template <class X>
        requires requires(const X &x) { x.evaluate(); }
    std::string str(const X &x)
    {
        const auto m = x.evaluate();
        constexpr auto blade_list = std::remove_cvref_t<decltype(m)>::bladeList();
        std::string s;
        for (int k = 0; k < m.size; ++k)
        {
            const std::string c = str(double(m.vector()(k)));
            if (c == "0")
            {
                continue;
            }
            const bool negative = c.front() == '-';
            s += s.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
            s += negative ? c.substr(1) : c;
            s += blade_list[k] == gafro::blades::scalar ? "" : " " + std::string(gafro::bladeName(blade_list[k]));
        }
        return s.empty() ? "0" : s;
    }
}  // namespace examples
