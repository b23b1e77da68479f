// gafro's URDF loader (target gafro::urdf, built where tinyxml2 is found): System from URDF files and text.
#pragma once

#include <gafro/robot.hpp>
#include <gafro/robot/UrdfLoader.hxx>
