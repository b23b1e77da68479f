// Orocos KDL as the reference for a manipulator's kinematics and dynamics, built from the same URDF file.
// KDL-facing code must not be compiled with -march=native: the prebuilt KDL then crashes in its
// destructors (Eigen alignment mismatch).
#pragma once

#include <gafro/robot.hpp>
#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <map>
#include <random>

namespace gafro_test
{
    using namespace gafro;

    /// The inertia of a segment and everything below it, in the segment's frame, with each joint below at its
    /// `held` position (0 when it is not listed), by KDL's own frame and inertia arithmetic.
    inline KDL::RigidBodyInertia subtreeInertia(const KDL::SegmentMap::const_iterator &element, const std::map<std::string, double> &held)
    {
        KDL::RigidBodyInertia total = GetTreeElementSegment(element->second).getInertia();
        for (const auto &child : GetTreeElementChildren(element->second))
        {
            const KDL::Segment &c = GetTreeElementSegment(child->second);
            const auto h = held.find(c.getJoint().getName());
            total = total + c.pose(h == held.end() ? 0.0 : h->second) * subtreeInertia(child, held);
        }
        return total;
    }

    /// The KDL chain from `root` to `tip`, with the inertias of the subtrees off the chain (the Panda's fingers,
    /// a humanoid's other limbs) added to the segment they hang from, their joints at the `held` positions (as
    /// gafro::holdingJointsOffChain holds them; 0 when not listed), so that both models describe the same bodies.
    inline KDL::Chain chainWithRigidAttachments(const KDL::Tree &tree, const std::string &root, const std::string &tip,
                                                const std::map<std::string, double> &held = {})
    {
        KDL::Chain chain;
        EXPECT_TRUE(tree.getChain(root, tip, chain));
        KDL::Chain out;
        for (unsigned k = 0; k < chain.getNrOfSegments(); ++k)
        {
            const KDL::Segment &segment = chain.getSegment(k);
            KDL::RigidBodyInertia inertia = segment.getInertia();
            const auto element = tree.getSegment(segment.getName());
            for (const auto &child : GetTreeElementChildren(element->second))
            {
                const KDL::Segment &c = GetTreeElementSegment(child->second);
                const bool on_chain = k + 1 < chain.getNrOfSegments() && chain.getSegment(k + 1).getName() == c.getName();
                if (!on_chain)
                {
                    const auto h = held.find(c.getJoint().getName());
                    inertia = inertia + c.pose(h == held.end() ? 0.0 : h->second) * subtreeInertia(child, held);
                }
            }
            out.addSegment(KDL::Segment(segment.getName(), segment.getJoint(), segment.getFrameToTip(), inertia));
        }
        return out;
    }

    /// FK, the world-aligned Jacobian, RNEA (with and without an end-effector wrench), the mass matrix and
    /// ABA at 1000 random states, each within 1e-9 of KDL on the chain from `root` to `tip`.
    template <int N>
    void compareWithKdl(const Manipulator<double, N> &robot, const std::string &urdf, const std::string &root, const std::string &tip,
                        const std::map<std::string, double> &held = {}, int samples = 1000)
    {
        using Vector = Eigen::Matrix<double, N, 1>;
        const int n = robot.dof();
        KDL::Tree tree;
        ASSERT_TRUE(kdl_parser::treeFromFile(urdf, tree));
        const KDL::Chain chain = chainWithRigidAttachments(tree, root, tip, held);
        ASSERT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(n));
        const KDL::Vector gravity(0.0, 0.0, -9.81);
        KDL::ChainFkSolverPos_recursive fk(chain);
        KDL::ChainJntToJacSolver jacobian(chain);
        KDL::ChainIdSolver_RNE id(chain, gravity);
        KDL::ChainFdSolver_RNE fd(chain, gravity);
        KDL::ChainDynParam dynamics(chain, gravity);

        std::mt19937 rng(42);
        std::uniform_real_distribution<double> u(-2.0, 2.0);
        for (int sample = 0; sample < samples; ++sample)
        {
            const Vector q = robot.getRandomConfiguration(rng);
            Vector dq(n), ddq(n);
            for (int i = 0; i < n; ++i)
            {
                dq(i) = u(rng);
                ddq(i) = u(rng);
            }
            KDL::JntArray kq(n), kdq(n), kddq(n), ktau(n), kacc(n);
            kq.data = q;
            kdq.data = dq;
            kddq.data = ddq;

            KDL::Frame frame;
            ASSERT_GE(fk.JntToCart(kq, frame), 0);
            Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
            for (int r = 0; r < 3; ++r)
            {
                for (int c = 0; c < 3; ++c)
                {
                    expected(r, c) = frame.M(r, c);
                }
                expected(r, 3) = frame.p(r);
            }
            ASSERT_LT((robot.getEEMotor(q).toTransformationMatrix() - expected).cwiseAbs().maxCoeff(), 1e-9) << "EE pose, sample " << sample;

            KDL::Jacobian kj(n);
            ASSERT_GE(jacobian.JntToJac(kq, kj), 0);
            ASSERT_LT((ScrewLayout<double>::toLinearAngular(robot.getJacobian(q, ReferenceFrame::local_world_aligned)) - kj.data).cwiseAbs().maxCoeff(), 1e-9) << "Jacobian, sample " << sample;

            KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
            ASSERT_GE(id.CartToJnt(kq, kdq, kddq, none, ktau), 0);
            const Vector tau = robot.computeJointTorques(q, dq, ddq);
            ASSERT_LT((tau - ktau.data).cwiseAbs().maxCoeff(), 1e-9) << "RNEA, sample " << sample;

            // With an external wrench on the end effector (KDL: on the last segment, in its frame).
            const Eigen::Vector3d force(u(rng), u(rng), u(rng)), torque(u(rng), u(rng), u(rng));
            KDL::Wrenches external = none;
            external.back() = KDL::Wrench(KDL::Vector(force.x(), force.y(), force.z()), KDL::Vector(torque.x(), torque.y(), torque.z()));
            ASSERT_GE(id.CartToJnt(kq, kdq, kddq, external, ktau), 0);
            const Wrench<double> wrench(torque, force);
            Vector with_wrench;
            if constexpr (N == Eigen::Dynamic)
            {
                // A run-time-size manipulator takes the end effector's wrench as System does, by the link's name.
                const std::string ee_link = robot.getJoint(robot.getEEJoint()).getChildLink();
                with_wrench = robot.computeJointTorques(q, dq, ddq, Eigen::Vector3d(0, 0, -9.81), { { ee_link, wrench } });
            }
            else
            {
                with_wrench = robot.computeJointTorques(q, dq, ddq, Eigen::Vector3d(0, 0, -9.81), &wrench);
            }
            ASSERT_LT((with_wrench - ktau.data).cwiseAbs().maxCoeff(), 1e-9) << "RNEA with an end-effector wrench, sample " << sample;

            KDL::JntSpaceInertiaMatrix km(n);
            ASSERT_GE(dynamics.JntToMass(kq, km), 0);
            ASSERT_LT((robot.getMassMatrix(q) - km.data).cwiseAbs().maxCoeff(), 1e-9) << "mass matrix, sample " << sample;

            KDL::JntArray torques(n);
            torques.data = tau;
            ASSERT_GE(fd.CartToJnt(kq, kdq, torques, none, kacc), 0);
            const Vector acceleration = robot.computeJointAccelerations(q, dq, tau);
            ASSERT_LT((acceleration - kacc.data).cwiseAbs().maxCoeff(), 1e-9 * (1 + kacc.data.cwiseAbs().maxCoeff())) << "ABA, sample " << sample;
            ASSERT_LT((acceleration - ddq).cwiseAbs().maxCoeff(), 1e-8) << "FD(ID(ddq)) = ddq, sample " << sample;
        }
    }
}  // namespace gafro_test
