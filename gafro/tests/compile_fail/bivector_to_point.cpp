// Assigning an expression with blades a Point lacks (here a bivector) to a Point does not compile.
#include <gafro/gafro.hpp>

gafro::Point<double> assign()
{
    const gafro::Point<double> a(1.0, 2.0, 3.0);
    const gafro::Point<double> b(0.0, 1.0, 0.0);
#ifdef GAFRO_EXPECT_COMPILE_ERROR
    gafro::Point<double> p = a ^ b;  // a point pair, grade 2
#else
    gafro::Point<double> p = a + b;
#endif
    return p;
}
