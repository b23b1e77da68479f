// The Franka Emika Panda arm.
#pragma once

#include <gafro/robot/Manipulator.hxx>
#include <gafro/robot/SystemLoader.hxx>

namespace gafro
{
    /// The Franka Emika Panda: 7 revolute joints; hand and fingers rigid. Loaded from panda.yaml (shipped
    /// with gafro, generated from panda.urdf); the default end effector is the tool centre point
    /// `panda_hand_tcp_joint`, 0.1034 m beyond the hand.
    template <class T>
    class FrankaEmikaRobot : public Manipulator<T, 7>
    {
      public:
        explicit FrankaEmikaRobot(const std::string &end_effector_joint = "panda_hand_tcp_joint")
          : Manipulator<T, 7>(loadSystem<T>(robotDirectory() + "/panda.yaml"), end_effector_joint)
        {}
    };

    /// The Universal Robots UR5: 6 revolute joints, end effector `wrist_3_link` (its parent joint
    /// `wrist_3_joint`). Loaded from ur5.yaml, generated from ur5.urdf.
    template <class T>
    class UR5 : public Manipulator<T, 6>
    {
      public:
        explicit UR5(const std::string &end_effector_joint = "wrist_3_joint")
          : Manipulator<T, 6>(loadSystem<T>(robotDirectory() + "/ur5.yaml"), end_effector_joint)
        {}
    };

}  // namespace gafro
