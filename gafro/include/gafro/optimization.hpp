// gafro optimisation: inverse kinematics towards motors and geometric primitives, and its costs; optimal control of a
// manipulator (the shooting problem, box-FDDP) and model predictive control.
#pragma once

#include <gafro/optimization/BoxFddp.hxx>
#include <gafro/optimization/InverseKinematics.hxx>
#include <gafro/optimization/ManipulatorShootingProblem.hxx>
#include <gafro/optimization/ModelPredictiveControl.hxx>
#include <gafro/optimization/SingleManipulatorTarget.hxx>
#include <gafro/robot.hpp>
