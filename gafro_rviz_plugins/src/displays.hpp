// The display classes: PrimitiveDisplay on each Stamped message, with the properties that kind needs.
#pragma once

#ifndef Q_MOC_RUN
#include <gafro_msgs/CircleStamped.h>
#include <gafro_msgs/LineStamped.h>
#include <gafro_msgs/MultivectorStamped.h>
#include <gafro_msgs/PlaneStamped.h>
#include <gafro_msgs/PointPairStamped.h>
#include <gafro_msgs/PointStamped.h>
#include <gafro_msgs/PrimitivesStamped.h>
#include <gafro_msgs/SphereStamped.h>
#endif

#include "primitive_display.hpp"

namespace gafro_rviz_plugins
{
    class PointDisplay : public PrimitiveDisplay<gafro_msgs::PointStamped>
    {
      public:
        PointDisplay();
    };

    class PointPairDisplay : public PrimitiveDisplay<gafro_msgs::PointPairStamped>
    {
      public:
        PointPairDisplay();
    };

    class LineDisplay : public PrimitiveDisplay<gafro_msgs::LineStamped>
    {
      public:
        LineDisplay();
    };

    class CircleDisplay : public PrimitiveDisplay<gafro_msgs::CircleStamped>
    {
      public:
        CircleDisplay();
    };

    class PlaneDisplay : public PrimitiveDisplay<gafro_msgs::PlaneStamped>
    {
      public:
        PlaneDisplay();
    };

    class SphereDisplay : public PrimitiveDisplay<gafro_msgs::SphereStamped>
    {
      public:
        SphereDisplay();
    };

    /// Recognises what the multivector is and draws it as that; the "Recognised" status says what it found.
    class MultivectorDisplay : public PrimitiveDisplay<gafro_msgs::MultivectorStamped>
    {
      public:
        MultivectorDisplay();
    };

    /// Every primitive of a PrimitivesStamped message, in one colour.
    class PrimitivesDisplay : public PrimitiveDisplay<gafro_msgs::PrimitivesStamped>
    {
      public:
        PrimitivesDisplay();
    };
}  // namespace gafro_rviz_plugins
