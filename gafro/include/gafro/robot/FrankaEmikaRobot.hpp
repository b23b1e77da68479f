// The Franka Emika Panda arm.
#pragma once

#include <gafro/robot/Manipulator.hxx>
#include <gafro/robot/SystemLoader.hxx>

namespace gafro
{
    /// The Franka Emika Panda of franka_description: 7 revolute arm joints, the hand turned by -45 degrees
    /// about the flange's z axis, two prismatic fingers (the second following the first). Loaded from
    /// panda.yaml (shipped with gafro, generated from panda.urdf); the fingers are held closed (at 0), so
    /// that the manipulator is the arm's 7 joints; the default end effector is the tool centre point
    /// `panda_hand_tcp_joint`, 0.1034 m beyond the hand, franka_ros' `panda_hand_tcp`.
    template <class T>
    class FrankaEmikaRobot : public Manipulator<T, 7>
    {
      public:
        explicit FrankaEmikaRobot(const std::string &end_effector_joint = "panda_hand_tcp_joint")
          : Manipulator<T, 7>(holdingJointsOffChain(loadSystem<T>(robotDirectory() + "/panda.yaml"), end_effector_joint), end_effector_joint)
        {}
    };

}  // namespace gafro
