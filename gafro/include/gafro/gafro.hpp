// gafro: geometric algebra for robotics. The umbrella header of the algebra.
#pragma once

#include <gafro/algebra/Algebra.hpp>
#include <gafro/algebra/cga/Circle.hxx>
#include <gafro/algebra/cga/Classification.hxx>
#include <gafro/algebra/cga/Dilator.hxx>
#include <gafro/algebra/cga/Incidence.hxx>
#include <gafro/algebra/cga/Line.hxx>
#include <gafro/algebra/cga/Motor.hxx>
#include <gafro/algebra/cga/Plane.hxx>
#include <gafro/algebra/cga/Point.hxx>
#include <gafro/algebra/cga/PointPair.hxx>
#include <gafro/algebra/cga/Rotor.hxx>
#include <gafro/algebra/cga/Sphere.hxx>
#include <gafro/algebra/cga/Translator.hxx>
#include <gafro/algebra/cga/Vectors.hxx>
