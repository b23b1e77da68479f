// Compiled by scripts/run_tests.sh against an installed (and moved) gafro twice: through find_package and the
// gafro::io target (CMakeLists.txt here), and without CMake with only `pkg-config --cflags --libs gafro`. Either way
// the shipped robots must be found where the installation now is.
#include <gafro/robot.hpp>

#include <iostream>

int main()
{
    try
    {
        const gafro::System<double> panda = gafro::loadSystem<double>(gafro::robotDirectory() + "/panda.yaml");
        std::cout << "robot directory " << gafro::robotDirectory() << ": panda with " << panda.getJoints().size() << " joints\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << e.what() << "\n";
        return 1;
    }
}
