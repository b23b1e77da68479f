// Reading a blade that a type does not store does not compile.
#include <gafro/gafro.hpp>

double read()
{
    const gafro::Vector<double> v(1.0, 2.0, 3.0);
#ifdef GAFRO_EXPECT_COMPILE_ERROR
    return v.get<gafro::blades::e0>();  // a Vector has e1, e2, e3 only
#else
    return v.get<gafro::blades::e1>();
#endif
}
