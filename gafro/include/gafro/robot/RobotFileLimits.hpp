// The values a robot file may hold (YAML robot files and URDF): beyond these a value is a mistake (a unit
// slip, a missing decimal point), not a robot, and the loaders reject it with the accepted range.
#pragma once

#include <numbers>

namespace gafro
{
    struct RobotFileLimits
    {
        /// Largest |coordinate| of an origin (xyz) and largest size of a visual shape, in metres: 1000 km,
        /// far beyond any robot, and small enough that mass times length squared stays finite and precise
        /// in float as in double.
        static constexpr double length()
        {
            return 1e6;
        }

        /// Largest |angle| of an origin's roll, pitch and yaw, in radians: two turns either way. Larger values
        /// are almost always degrees written for radians.
        static constexpr double angle()
        {
            return 4 * std::numbers::pi;
        }

        /// Largest |lower| and |upper| joint position limit, in radians (revolute, continuous) or metres
        /// (prismatic).
        static constexpr double position()
        {
            return 1e6;
        }

        /// Largest mass of a link, in kilograms.
        static constexpr double mass()
        {
            return 1e6;
        }

        /// Largest |entry| of an inertia tensor, in kg m^2: the largest mass at 1 km from the axis.
        static constexpr double inertia()
        {
            return 1e12;
        }

        /// Largest |multiplier| of a mimic joint (a follower moving a thousand times its master is a typo).
        static constexpr double mimicMultiplier()
        {
            return 1e3;
        }

        /// Largest |factor| of a mesh's scale.
        static constexpr double scale()
        {
            return 1e6;
        }
    };

}  // namespace gafro
