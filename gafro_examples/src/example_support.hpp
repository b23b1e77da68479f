// What the tutorial programs share: a log of the independent checks they perform.
#pragma once

#include <cmath>
#include <iostream>
#include <string>

namespace examples
{
    /// Collects the numerical discrepancies of the independent checks and prints each one.
    struct ErrorLog
    {
        double max_error = 0.0;

        void add(const std::string &label, double error)
        {
            std::cout << "  verify " << label << ": " << error << "\n";
            if (std::isnan(max_error))
            {
                return;
            }
            if (std::isnan(error) || error > max_error)
            {
                max_error = error;
            }
        }
    };

    template <class A, class B>
    double maxAbsDiff(const A &a, const B &b)
    {
        return (a - b).cwiseAbs().maxCoeff();
    }
}  // namespace examples
