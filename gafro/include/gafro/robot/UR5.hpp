// The Universal Robots UR5 arm.
#pragma once

#include <gafro/robot/Manipulator.hxx>
#include <gafro/robot/SystemLoader.hxx>

namespace gafro
{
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
