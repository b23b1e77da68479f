// Systems of links and joints: trees of rigid bodies, their kinematics and dynamics.
#pragma once

#include <Eigen/Core>
#include <gafro/physics/Inertia.hpp>
#include <gafro/physics/Twist.hpp>
#include <gafro/robot/Joint.hpp>
#include <gafro/robot/KinematicChain.hpp>
#include <gafro/robot/Link.hpp>
#include <gafro/robot/algorithm/RigidBodyModel.hpp>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gafro
{
    /// Thrown by System::finalize for an invalid system, and by System for a name it does not have; the
    /// message names the element and the problem. element() and elementName() say which link or joint the
    /// error is about (the loaders turn that into the line of the file that defines it).
    class SystemError : public std::invalid_argument
    {
      public:
        enum class Element
        {
            system,  // the system as a whole (several roots, no links), or a call
            link,
            joint
        };

        using std::invalid_argument::invalid_argument;
        SystemError(const std::string &message, Element element, std::string name);

        [[nodiscard]] Element element() const;
        /// The link's or joint's name; empty for Element::system.
        [[nodiscard]] const std::string &elementName() const;

      private:
        Element element_ = Element::system;
        std::string element_name_;
    };

    /// A tree of links connected by joints. Links and joints are added by value; each joint names its
    /// parent and child link. finalize() validates the tree and prepares the algorithms, which then take
    /// joint vectors ordered as getJointNames() (moving joints, parents before children).
    template <class T>
    class System
    {
      public:
        using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
        using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
        using Vector3 = Eigen::Matrix<T, 3, 1>;

        explicit System(std::string name = "");

        [[nodiscard]] const std::string &getName() const;

        void addLink(const Link<T> &link);
        void addJoint(const Joint<T> &joint);

        /// Connect a joint to its parent and child links by name.
        void setJointParent(const std::string &joint, const std::string &link);
        void setJointChild(const std::string &joint, const std::string &link);

        /// Register the chain from the root to `tip_joint` under `name` (after finalize()).
        void addKinematicChain(const std::string &name, const std::string &tip_joint);
        [[nodiscard]] const KinematicChain<T> &getKinematicChain(const std::string &name) const;

        /// Validates the system: unique names; every joint has an existing parent and child link; every link
        /// has at most one parent joint; one root link; no cycle; masses >= 0; inertia tensors positive
        /// semi-definite and meeting the triangle inequality; non-zero finite axes (Joint::setAxis normalises
        /// them); lower <= upper limits; velocity and effort limits >= 0. Throws SystemError naming the
        /// element. Never loops: the checks are linear in the number of elements.
        void finalize();
        [[nodiscard]] bool isFinalized() const;

        [[nodiscard]] const std::vector<Link<T>> &getLinks() const;
        [[nodiscard]] const std::vector<Joint<T>> &getJoints() const;
        [[nodiscard]] const Link<T> &getLink(const std::string &name) const;
        [[nodiscard]] const Joint<T> &getJoint(const std::string &name) const;
        [[nodiscard]] bool hasLink(const std::string &name) const;
        [[nodiscard]] bool hasJoint(const std::string &name) const;
        [[nodiscard]] const std::string &getRootLink() const;

        /// Number of moving joints.
        [[nodiscard]] int getDoF() const;
        /// The moving joints in the order of the joint vectors.
        [[nodiscard]] const std::vector<std::string> &getJointNames() const;

        /// Pose of a link frame in the root link frame.
        [[nodiscard]] Motor<T> computeLinkMotor(const std::string &link, const Vector &q) const;
        /// Poses of all links, in the order of getLinks().
        [[nodiscard]] std::vector<Motor<T>> computeLinkMotors(const Vector &q) const;

        /// Inverse dynamics (RNEA). `wrenches` are applied by the environment to the named links, each in
        /// its link frame about the link origin.
        [[nodiscard]] Vector computeJointTorques(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity = Vector3(0, 0, -9.81),
                                   const std::map<std::string, Wrench<T>> &wrenches = {}) const;

        /// Forward dynamics (articulated-body algorithm, O(n)).
        [[nodiscard]] Vector computeJointAccelerations(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity = Vector3(0, 0, -9.81),
                                         const std::map<std::string, Wrench<T>> &wrenches = {}) const;

        /// Joint-space inertia matrix (CRBA).
        [[nodiscard]] Matrix getMassMatrix(const Vector &q) const;

        /// For a link: the body it belongs to (-1: the fixed base) and its pose in that body's frame.
        [[nodiscard]] std::pair<int, Motor<T>> getLinkPlacement(const std::string &link) const;

      protected:
        /// The prepared rigid-body model (after finalize()), an implementation type: the public interface is
        /// this class's (and Manipulator's) functions.
        [[nodiscard]] const detail::RigidBodyModel<T, Eigen::Dynamic> &getModel() const;

      private:
        void requireFinalized(const char *what) const;
        void checkSize(const Vector &v, const char *what, const char *argument) const;
        [[nodiscard]] detail::BodyArray<detail::Vector6<T>, Eigen::Dynamic> externalForces(const std::map<std::string, Wrench<T>> &wrenches) const;

        std::string name_;
        std::vector<Link<T>> links_;
        std::vector<Joint<T>> joints_;
        std::map<std::string, int> link_index_;
        std::map<std::string, int> joint_index_;
        std::map<std::string, KinematicChain<T>> chains_;

        bool finalized_ = false;
        std::string root_;
        std::vector<std::string> joint_names_;
        detail::RigidBodyModel<T, Eigen::Dynamic> model_;
        std::vector<int> link_body_;
        std::vector<Motor<T>> link_offset_;
    };

}  // namespace gafro
