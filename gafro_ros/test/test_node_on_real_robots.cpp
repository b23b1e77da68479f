// The inverse-kinematics node on five vendors' URDF files (node_on_real_robots.test): random reachable targets of
// each chain, computed and checked by Orocos KDL on the same file, the limits read by urdfdom; the node's
// ~joint_states names every moving joint of the robot (followers included) for robot_state_publisher.
#include "kdl_frame.hpp"

#include <gafro_msgs/ReachPrimitive.h>
#include <gafro_msgs/SolveInverseKinematics.h>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <mutex>
#include <numbers>
#include <random>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <urdf_parser/urdf_parser.h>

namespace
{
    std::string directory;

    struct Robot
    {
        std::string ns, file, base_link, tip_link;
        bool pose;  // a pose target; else the tip's origin onto a point (a 3-joint leg cannot take every orientation)
        std::size_t moving_joints;
    };

    /// The chain from base_link to tip_link by KDL, its joints' limits by urdfdom.
    struct Oracle
    {
        KDL::Chain chain;
        std::vector<std::string> names;
        std::vector<std::pair<double, double>> limits;

        explicit Oracle(const Robot &robot)
        {
            const std::string urdf = directory + "/" + robot.file;
            KDL::Tree tree;
            EXPECT_TRUE(kdl_parser::treeFromFile(urdf, tree));
            EXPECT_TRUE(tree.getChain(robot.base_link, robot.tip_link, chain));
            const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf);
            for (const KDL::Segment &segment : chain.segments)
            {
                if (segment.getJoint().getType() == KDL::Joint::None)
                {
                    continue;
                }
                names.push_back(segment.getJoint().getName());
                const urdf::JointConstSharedPtr joint = model->getJoint(names.back());
                if (joint->type == urdf::Joint::CONTINUOUS || !joint->limits)
                {
                    limits.emplace_back(-std::numbers::pi, std::numbers::pi);
                }
                else if (joint->safety && joint->safety->soft_lower_limit < joint->safety->soft_upper_limit)
                {
                    // The node's default (~use_soft_limits): the safety controller's soft range within the limits.
                    limits.emplace_back(std::max(joint->limits->lower, joint->safety->soft_lower_limit),
                                        std::min(joint->limits->upper, joint->safety->soft_upper_limit));
                }
                else
                {
                    limits.emplace_back(joint->limits->lower, joint->limits->upper);
                }
            }
        }

        KDL::JntArray random(std::mt19937 &rng) const
        {
            KDL::JntArray q(static_cast<unsigned>(names.size()));
            for (std::size_t i = 0; i < names.size(); ++i)
            {
                q(static_cast<unsigned>(i)) = std::uniform_real_distribution<double>(limits[i].first, limits[i].second)(rng);
            }
            return q;
        }

        Eigen::Isometry3d pose(const KDL::JntArray &q) const
        {
            KDL::ChainFkSolverPos_recursive fk(chain);
            KDL::Frame f;
            EXPECT_GE(fk.JntToCart(q, f), 0);
            return gafro_ros_test::toIsometry(f);
        }

        /// KDL's pose for the node's solution, joints by name; every chain joint must be named.
        Eigen::Isometry3d pose(const sensor_msgs::JointState &state) const
        {
            KDL::JntArray q(static_cast<unsigned>(names.size()));
            for (std::size_t i = 0; i < names.size(); ++i)
            {
                const auto at = std::find(state.name.begin(), state.name.end(), names[i]);
                EXPECT_NE(at, state.name.end()) << names[i];
                q(static_cast<unsigned>(i)) = at == state.name.end() ? 0.0 : state.position[at - state.name.begin()];
            }
            return pose(q);
        }
    };

    double poseError(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b)
    {
        return std::max((a.translation() - b.translation()).norm(), Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
    }

    // The joint counts are SOURCES.md's (the NAO: 42 moving joints, 17 of them followers).
    const Robot robots[] = {
        { "panda", "franka_panda.urdf", "panda_link0", "panda_hand_tcp", true, 9 },
        { "ur10", "ur10.urdf", "world", "ee_link", true, 6 },
        { "iiwa", "kuka_iiwa7.urdf", "world", "iiwa_link_ee", true, 7 },
        { "solo", "solo12.urdf", "base_link", "FL_FOOT", false, 12 },
        { "nao", "nao.urdf", "torso", "l_wrist", true, 42 },
    };
}  // namespace

TEST(NodeOnRealRobots, SolvesEachChainCheckedByKdl)
{
    ros::NodeHandle node;
    for (const Robot &robot : robots)
    {
        SCOPED_TRACE(robot.ns);
        const Oracle oracle(robot);
        ASSERT_FALSE(oracle.names.empty());
        ASSERT_TRUE(ros::service::waitForService("/" + robot.ns + "/solve_inverse_kinematics", ros::Duration(60)));
        ros::ServiceClient pose = node.serviceClient<gafro_msgs::SolveInverseKinematics>("/" + robot.ns + "/solve_inverse_kinematics");
        ros::ServiceClient primitive = node.serviceClient<gafro_msgs::ReachPrimitive>("/" + robot.ns + "/reach_primitive");
        // Written on the spinner's thread, read on this one.
        std::mutex mutex;
        sensor_msgs::JointState::ConstPtr published;
        const ros::Subscriber states = node.subscribe<sensor_msgs::JointState>("/" + robot.ns + "/ik/joint_states", 10,
                                                                               [&](const sensor_msgs::JointState::ConstPtr &m) {
                                                                                   const std::lock_guard<std::mutex> lock(mutex);
                                                                                   published = m;
                                                                               });
        const auto latest = [&] {
            const std::lock_guard<std::mutex> lock(mutex);
            return published;
        };
        std::mt19937 rng(17);
        int solved = 0;
        const int trials = 50;
        // A call that fails in transport (seen rarely while another rostest starts beside this one: the node reported
        // "Buffer Overrun" deserializing a request) is repeated once and counted; a second failure, or more than one
        // per robot, fails the test.
        int transport_failures = 0;
        const auto call = [&transport_failures](ros::ServiceClient &client, auto &srv) {
            if (client.call(srv))
            {
                return true;
            }
            ++transport_failures;
            ros::Duration(0.1).sleep();
            return client.call(srv);
        };
        for (int k = 0; k < trials; ++k)
        {
            const Eigen::Isometry3d target = oracle.pose(oracle.random(rng));
            if (robot.pose)
            {
                gafro_msgs::SolveInverseKinematics srv;
                srv.request.target.header.frame_id = robot.base_link;
                srv.request.target.pose = gafro_ros_test::poseMsg(target);
                ASSERT_TRUE(call(pose, srv));
                if (srv.response.success)
                {
                    ++solved;
                    EXPECT_LT(poseError(oracle.pose(srv.response.solution), target), 1e-6) << "target " << k;
                }
            }
            else
            {
                gafro_msgs::ReachPrimitive srv;
                srv.request.target.header.frame_id = robot.base_link;
                gafro_msgs::Point point;
                point.position.x = target.translation().x();
                point.position.y = target.translation().y();
                point.position.z = target.translation().z();
                srv.request.target.primitives.points.push_back(point);
                srv.request.tool.points.emplace_back();  // the tip frame's origin
                ASSERT_TRUE(call(primitive, srv));
                if (srv.response.success)
                {
                    ++solved;
                    EXPECT_LT((oracle.pose(srv.response.solution).translation() - target.translation()).norm(), 1e-6) << "target " << k;
                }
            }
        }
        EXPECT_GE(solved, trials - 1) << "of " << trials << " reachable targets";
        EXPECT_LE(transport_failures, 1) << "service calls that failed in transport";
        // The last solution's state: every moving joint of the robot, finite.
        for (int wait = 0; wait < 100 && (!latest() || latest()->name.size() != robot.moving_joints); ++wait)
        {
            ros::Duration(0.02).sleep();
        }
        const sensor_msgs::JointState::ConstPtr last = latest();
        ASSERT_TRUE(last);
        EXPECT_EQ(last->name.size(), robot.moving_joints);
        for (const double x : last->position)
        {
            EXPECT_TRUE(std::isfinite(x));
        }
    }
}

int main(int argc, char **argv)
{
    testing::InitGoogleTest(&argc, argv);
    ros::init(argc, argv, "node_on_real_robots");
    ros::NodeHandle private_node("~");
    directory = private_node.param<std::string>("directory", "");
    ros::AsyncSpinner spinner(1);
    spinner.start();
    return RUN_ALL_TESTS();
}
