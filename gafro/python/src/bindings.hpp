// The bindings, one function per area, each defined in the file of the area's name; module.cpp calls them in the order
// listed here. The functions that add to a class take it from the one that defines it.
#pragma once

#include "common.hpp"
#include "manipulator.hpp"

namespace gafro_python
{
    /// errors.cpp: C++'s exceptions as ValueError and RuntimeError, and gafro's own exception classes.
    void bindErrors(py::module_ &m);

    /// algebra.cpp: the blades, the general multivector and the products and duals of any multivectors.
    void bindAlgebra(py::module_ &m);
    /// primitives.cpp: the vectors and the geometric primitives (points to spheres).
    void bindPrimitives(py::module_ &m);
    /// versors.cpp: rotors, translators, motors and dilators with their generators and products.
    void bindVersors(py::module_ &m);
    /// screws.cpp: twists, wrenches and the screw layout.
    void bindScrews(py::module_ &m);
    /// incidence.cpp: intersections, reflections, projections and distances of primitives.
    void bindIncidence(py::module_ &m);

    /// system_structure.cpp: joint types, inertias, joints, links, kinematic chains and the class System; returned for
    /// the areas that add to it.
    py::class_<gafro::System<double>> bindSystemStructure(py::module_ &m);
    /// system_dynamics.cpp: inverse and forward dynamics and the mass matrix of a System, single and batched.
    void bindSystemDynamics(py::class_<gafro::System<double>> &system);
    /// robot_files.cpp: the loaders and writers of robot files (YAML, and URDF where gafro::urdf is built).
    void bindRobotFiles(py::module_ &m);

    /// manipulator_class.cpp: the class Manipulator (construction, its system, limits and random configurations);
    /// returned for the areas that add to it.
    py::class_<PyManipulator> bindManipulatorClass(py::module_ &m);
    /// manipulator_kinematics.cpp: ReferenceFrame, poses and Jacobians, single and batched.
    void bindManipulatorKinematics(py::module_ &m, py::class_<PyManipulator> &manipulator);
    /// manipulator_dynamics.cpp: inverse and forward dynamics and the mass matrix of a Manipulator, single and batched.
    void bindManipulatorDynamics(py::class_<PyManipulator> &manipulator);
    /// manipulator_class.cpp: the shipped robots FrankaEmikaRobot and UR5, subclasses of Manipulator.
    void bindShippedRobots(py::module_ &m);

    /// optimization.cpp: inverse kinematics (options, results, primitive targets, the solvers).
    void bindOptimization(py::module_ &m);
    /// optimal_control.cpp: the Panda's optimal control (cost weights, results, the box-FDDP solve, model predictive control).
    void bindOptimalControl(py::module_ &m);

}  // namespace gafro_python
