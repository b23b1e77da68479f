// gafro robot modeling: systems, manipulators, robot files and the shipped robots. Inverse kinematics and
// the optimisation costs are in gafro/optimization.hpp.
#pragma once

#include <gafro/gafro.hpp>
#include <gafro/physics/Inertia.hxx>
#include <gafro/physics/Twist.hxx>
#include <gafro/robot/FrankaEmikaRobot.hpp>
#include <gafro/robot/Manipulator.hxx>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hxx>
#include <gafro/robot/UR5.hpp>
