// Joints: the connections of links. Value types; the joint type is data, not a virtual function.
#pragma once

#include <gafro/algebra/cga/Motor.hpp>
#include <limits>
#include <optional>
#include <string>

namespace gafro
{
    enum class JointType
    {
        fixed,
        revolute,
        continuous,
        prismatic
    };

    const char *toString(JointType type);

    template <class T>
    struct JointLimits
    {
        T lower = -std::numeric_limits<T>::infinity();
        T upper = std::numeric_limits<T>::infinity();
        T velocity = std::numeric_limits<T>::infinity();
        T effort = std::numeric_limits<T>::infinity();
    };

    /// A joint that follows another (URDF's <mimic>): its position is multiplier * q_master + offset. Joint
    /// vectors hold the independent joints only; a follower moves with its master.
    template <class T>
    struct JointMimic
    {
        std::string joint;
        T multiplier = T(1);
        T offset = T(0);
    };

    /// A joint between a parent and a child link. Its frame is the pose of the joint (and of the child
    /// link at q = 0) in the parent link's frame; a moving joint turns about (revolute, continuous) or
    /// slides along (prismatic) its unit axis, given in the joint frame, like a URDF joint.
    template <class T>
    class Joint
    {
      public:
        using Vector3 = Eigen::Matrix<T, 3, 1>;

        Joint(std::string name, JointType type);

        [[nodiscard]] const std::string &getName() const;
        [[nodiscard]] JointType getType() const;
        [[nodiscard]] bool isMoving() const;

        void setFrame(const Motor<T> &frame);
        [[nodiscard]] const Motor<T> &getFrame() const;

        /// Stores the axis normalised, as URDF parsers and KDL do: (0, 2, 0) and (0, 0.7071, 0.7071) become
        /// unit vectors. A zero or non-finite axis is stored as given, and System::finalize rejects it.
        void setAxis(const Vector3 &axis);
        [[nodiscard]] const Vector3 &getAxis() const;

        void setLimits(const JointLimits<T> &limits);
        [[nodiscard]] const JointLimits<T> &getLimits() const;

        /// Makes this moving joint a follower of `mimic.joint` (checked by System::finalize: the master must
        /// exist, chains of followers are resolved, a cycle is an error naming both joints). On a fixed joint
        /// a mimic has nothing to couple and is ignored, as URDF parsers do.
        void setMimic(const JointMimic<T> &mimic);
        void clearMimic();
        [[nodiscard]] const std::optional<JointMimic<T>> &getMimic() const;
        /// A moving joint with a mimic.
        [[nodiscard]] bool isFollower() const;

        void setParentLink(std::string link);
        void setChildLink(std::string link);
        [[nodiscard]] const std::string &getParentLink() const;
        [[nodiscard]] const std::string &getChildLink() const;

        /// The pose of the child link frame in the parent link frame at joint position q.
        [[nodiscard]] Motor<T> getMotor(const T &q) const;

      private:
        std::string name_;
        JointType type_;
        Motor<T> frame_;
        Vector3 axis_ = Vector3::UnitX();
        JointLimits<T> limits_;
        std::optional<JointMimic<T>> mimic_;
        std::string parent_;
        std::string child_;
    };

    template <class T>
    class FixedJoint : public Joint<T>
    {
      public:
        explicit FixedJoint(std::string name) : Joint<T>(std::move(name), JointType::fixed)
        {}
    };

    template <class T>
    class RevoluteJoint : public Joint<T>
    {
      public:
        explicit RevoluteJoint(std::string name) : Joint<T>(std::move(name), JointType::revolute)
        {}
    };

    template <class T>
    class ContinuousJoint : public Joint<T>
    {
      public:
        explicit ContinuousJoint(std::string name) : Joint<T>(std::move(name), JointType::continuous)
        {}
    };

    template <class T>
    class PrismaticJoint : public Joint<T>
    {
      public:
        explicit PrismaticJoint(std::string name) : Joint<T>(std::move(name), JointType::prismatic)
        {}
    };

}  // namespace gafro
