// gafro optimisation: inverse kinematics towards motors and geometric primitives, and its costs.
#pragma once

#include <gafro/optimization/InverseKinematics.hxx>
#include <gafro/optimization/SingleManipulatorTarget.hxx>
#include <gafro/robot.hpp>
