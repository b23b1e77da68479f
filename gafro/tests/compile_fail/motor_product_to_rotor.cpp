// The product of two motors is a Motor (versor products are closed), not a lazy expression that any type
// with room for its blades could take: a Rotor cannot hold it, even when both motors happen to be rotations.
#include <gafro/gafro.hpp>

int main()
{
    const gafro::Motor<double> a(gafro::Rotor<double>::fromAxisAngle({ 0.0, 0.0, 1.0 }, 0.5));
    const gafro::Motor<double> b(gafro::Rotor<double>::fromAxisAngle({ 1.0, 0.0, 0.0 }, 0.25));
#ifdef GAFRO_EXPECT_COMPILE_ERROR
    const gafro::Rotor<double> r = a * b;
#else
    const gafro::Rotor<double> r = (a * b).getRotor();
#endif
    return r.angle() > 0.0 ? 0 : 1;
}
