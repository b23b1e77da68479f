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

}  // namespace gafro
