// The Universal Robots UR5 (declared with FrankaEmikaRobot, which shares its loading).
#pragma once

#include <gafro/robot/FrankaEmikaRobot.hpp>
