// A Multivector must list its blades in ascending order.
#include <gafro/gafro.hpp>

#ifdef GAFRO_EXPECT_COMPILE_ERROR
gafro::Multivector<double, gafro::blades::e2, gafro::blades::e1> x;
#else
gafro::Multivector<double, gafro::blades::e1, gafro::blades::e2> x;
#endif
