// The extension module gafro._gafro: the areas of the bindings, each defined in the file named in bindings.hpp, in
// the order in which their classes are needed (a class is bound before the signatures and defaults that name it).
#include "bindings.hpp"

PYBIND11_MODULE(_gafro, m)
{
    m.doc() = "gafro: conformal geometric algebra for robotics. The C++ library's names, with numpy arrays in and out; a "
              "function that maps a batch of inputs (one per row) to a batch of results is named <single-sample name>Batch.";

    gafro_python::bindErrors(m);

    gafro_python::bindAlgebra(m);
    gafro_python::bindPrimitives(m);
    gafro_python::bindVersors(m);
    gafro_python::bindScrews(m);
    gafro_python::bindIncidence(m);

    auto system = gafro_python::bindSystemStructure(m);
    gafro_python::bindSystemDynamics(system);
    gafro_python::bindRobotFiles(m);

    auto manipulator = gafro_python::bindManipulatorClass(m);
    gafro_python::bindManipulatorKinematics(m, manipulator);
    gafro_python::bindManipulatorDynamics(manipulator);
    gafro_python::bindShippedRobots(m);

    gafro_python::bindOptimization(m);
    gafro_python::bindOptimalControl(m);
}
