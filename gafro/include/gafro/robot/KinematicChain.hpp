// Kinematic chains: the path of joints from the root link to a tip joint.
#pragma once

#include <string>
#include <vector>

namespace gafro
{
    template <class T>
    class KinematicChain
    {
      public:
        KinematicChain() = default;
        KinematicChain(std::string tip, std::vector<std::string> joints, std::vector<std::string> moving_joints);

        /// The tip joint.
        [[nodiscard]] const std::string &getTip() const;
        /// All joints from the root to the tip, fixed ones included.
        [[nodiscard]] const std::vector<std::string> &getJoints() const;
        /// The moving joints of the chain, root first.
        [[nodiscard]] const std::vector<std::string> &getMovingJoints() const;

      private:
        std::string tip_;
        std::vector<std::string> joints_;
        std::vector<std::string> moving_;
    };

    template <class T>
    KinematicChain<T>::KinematicChain(std::string tip, std::vector<std::string> joints, std::vector<std::string> moving_joints)
      : tip_(std::move(tip)), joints_(std::move(joints)), moving_(std::move(moving_joints))
    {}

    template <class T>
    const std::string &KinematicChain<T>::getTip() const
    {
        return tip_;
    }

    template <class T>
    const std::vector<std::string> &KinematicChain<T>::getJoints() const
    {
        return joints_;
    }

    template <class T>
    const std::vector<std::string> &KinematicChain<T>::getMovingJoints() const
    {
        return moving_;
    }

}  // namespace gafro
