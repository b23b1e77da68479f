// The inverse-kinematics node end to end: its services on random reachable poses and on primitives,
// targets in another tf frame, the topic path, and 10^4 malformed messages after which it still answers
// correctly. Solutions are checked with Orocos KDL's forward kinematics on the same URDF.
#include <Eigen/Geometry>
#include <gafro_msgs/ReachPrimitive.h>
#include <gafro_msgs/SolveInverseKinematics.h>
#include "kdl_frame.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <mutex>
#include <random>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

namespace
{
    const std::vector<std::string> joints = { "panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                                              "panda_joint5", "panda_joint6", "panda_joint7" };
    // The Panda's limits as the node uses them by default (~use_soft_limits): its URDF's <limit> ranges
    // intersected with its safety controllers' soft ranges.
    const double lower[] = { -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973 };
    const double upper[] = { 2.8973, 1.7628, 2.8973, -0.4, 2.8973, 3.7525, 2.8973 };

    class Kdl
    {
      public:
        explicit Kdl(const std::string &urdf)
        {
            KDL::Tree tree;
            EXPECT_TRUE(kdl_parser::treeFromFile(urdf, tree));
            EXPECT_TRUE(tree.getChain("panda_link0", "panda_hand_tcp", chain_));
        }

        /// The pose of panda_hand_tcp in panda_link0 for joint positions by name.
        Eigen::Isometry3d pose(const sensor_msgs::JointState &state) const
        {
            KDL::JntArray q(7);
            for (std::size_t i = 0; i < joints.size(); ++i)
            {
                const auto at = std::find(state.name.begin(), state.name.end(), joints[i]);
                EXPECT_NE(at, state.name.end()) << joints[i];
                q(static_cast<unsigned>(i)) = at == state.name.end() ? 0 : state.position[at - state.name.begin()];
            }
            return pose(q);
        }

        Eigen::Isometry3d pose(const KDL::JntArray &q) const
        {
            KDL::ChainFkSolverPos_recursive fk(chain_);
            KDL::Frame f;
            fk.JntToCart(q, f);
            return gafro_ros_test::toIsometry(f);
        }

      private:
        KDL::Chain chain_;
    };

    double poseError(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b)
    {
        return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
    }

    class InverseKinematicsNode : public testing::Test
    {
      protected:
        void SetUp() override
        {
            ros::NodeHandle("~").getParam("urdf", urdf_);
            kdl_ = std::make_unique<Kdl>(urdf_);
            ASSERT_TRUE(ros::service::waitForService("solve_inverse_kinematics", ros::Duration(30)));
            ASSERT_TRUE(ros::service::waitForService("reach_primitive", ros::Duration(30)));
            pose_ = node_.serviceClient<gafro_msgs::SolveInverseKinematics>("solve_inverse_kinematics", true);
            primitive_ = node_.serviceClient<gafro_msgs::ReachPrimitive>("reach_primitive", true);
        }

        KDL::JntArray randomConfiguration()
        {
            KDL::JntArray q(7);
            for (unsigned i = 0; i < 7; ++i)
            {
                q(i) = std::uniform_real_distribution<double>(lower[i], upper[i])(rng_);
            }
            return q;
        }

        ros::NodeHandle node_;
        std::string urdf_;
        std::unique_ptr<Kdl> kdl_;
        ros::ServiceClient pose_, primitive_;
        std::mt19937 rng_{ 11 };
    };
}  // namespace

// Before any request: the state is a stream (~publish_rate, default 50 Hz) naming every moving joint of the Panda
// (the arm, both fingers), at the middle of the arm's limits, so that robot_state_publisher's tf exists at once.
TEST_F(InverseKinematicsNode, StreamsTheRobotStateFromTheStart)
{
    std::mutex mutex;
    std::vector<sensor_msgs::JointState> received;
    const ros::Subscriber sub = node_.subscribe<sensor_msgs::JointState>("inverse_kinematics_node/joint_states", 100,
                                                                         [&](const sensor_msgs::JointState::ConstPtr &m) {
                                                                             const std::lock_guard<std::mutex> lock(mutex);
                                                                             received.push_back(*m);
                                                                         });
    ros::Duration(1.0).sleep();
    const std::lock_guard<std::mutex> lock(mutex);
    EXPECT_GE(received.size(), 10u) << "messages in 1 s at 50 Hz";
    ASSERT_FALSE(received.empty());
    const sensor_msgs::JointState &state = received.back();
    EXPECT_EQ(state.name.size(), 9u);
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        const auto at = std::find(state.name.begin(), state.name.end(), joints[i]);
        ASSERT_NE(at, state.name.end()) << joints[i];
        EXPECT_NEAR(state.position[at - state.name.begin()], 0.5 * (lower[i] + upper[i]), 1e-12) << joints[i];
    }
}

TEST_F(InverseKinematicsNode, SolvesRandomReachablePoses)
{
    int solved = 0;
    const int trials = 120;
    for (int k = 0; k < trials; ++k)
    {
        const Eigen::Isometry3d target = kdl_->pose(randomConfiguration());
        gafro_msgs::SolveInverseKinematics srv;
        srv.request.target.pose = gafro_ros_test::poseMsg(target);  // empty frame: the root link
        ASSERT_TRUE(pose_.call(srv));
        if (srv.response.success)
        {
            ++solved;
            EXPECT_EQ(srv.response.status, "converged");
            EXPECT_LT(poseError(kdl_->pose(srv.response.solution), target), 1e-6) << "pose " << k;
            EXPECT_LE(srv.response.residual, 1e-6);
            EXPECT_GT(srv.response.iterations, 0u);
            EXPECT_EQ(srv.response.solution.name, joints);
        }
    }
    EXPECT_GE(solved, trials - 1) << "of " << trials << " reachable poses";
}

TEST_F(InverseKinematicsNode, TakesTargetsInAnyTfFrame)
{
    tf2_ros::StaticTransformBroadcaster broadcaster;
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time::now();
    t.header.frame_id = "panda_link0";
    t.child_frame_id = "table";
    const Eigen::Isometry3d table = Eigen::Translation3d(0.2, -0.1, 0.05) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
    t.transform.translation.x = 0.2;
    t.transform.translation.y = -0.1;
    t.transform.translation.z = 0.05;
    const Eigen::Quaterniond q(table.linear());
    t.transform.rotation.w = q.w();
    t.transform.rotation.z = q.z();
    broadcaster.sendTransform(t);

    const Eigen::Isometry3d in_root = kdl_->pose(randomConfiguration());
    gafro_msgs::SolveInverseKinematics srv;
    srv.request.target.header.frame_id = "table";
    srv.request.target.pose = gafro_ros_test::poseMsg(table.inverse() * in_root);
    // The listener needs a moment to receive the static transform.
    for (int attempt = 0; attempt < 50; ++attempt)
    {
        ASSERT_TRUE(pose_.call(srv));
        if (srv.response.status.rfind("transform_error", 0) != 0)
        {
            break;
        }
        ros::Duration(0.1).sleep();
    }
    ASSERT_TRUE(srv.response.success) << srv.response.status;
    EXPECT_LT(poseError(kdl_->pose(srv.response.solution), in_root), 1e-6);

    srv.request.target.header.frame_id = "no_such_frame";
    ASSERT_TRUE(pose_.call(srv));
    EXPECT_FALSE(srv.response.success);
    EXPECT_EQ(srv.response.status.rfind("transform_error: ", 0), 0u) << srv.response.status;
    EXPECT_NE(srv.response.status.find("no_such_frame"), std::string::npos) << srv.response.status;
}

TEST_F(InverseKinematicsNode, ReachesPrimitivesWithATool)
{
    gafro_msgs::ReachPrimitive srv;
    // A point 5 cm ahead of the tool centre point onto the plane z = 0.35.
    gafro_msgs::Plane plane;
    plane.normal.z = 1;
    plane.distance = 0.35;
    srv.request.target.primitives.planes.push_back(plane);
    gafro_msgs::Point tool;
    tool.position.z = 0.05;
    srv.request.tool.points.push_back(tool);
    ASSERT_TRUE(primitive_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.status;
    EXPECT_NEAR((kdl_->pose(srv.response.solution) * Eigen::Vector3d(0, 0, 0.05)).z(), 0.35, 1e-6);
    ASSERT_EQ(srv.response.tool_at_solution.primitives.points.size(), 1u);
    EXPECT_NEAR(srv.response.tool_at_solution.primitives.points[0].position.z, 0.35, 1e-6);
    EXPECT_EQ(srv.response.tool_at_solution.header.frame_id, "panda_link0");

    // The same point onto a sphere of radius 0.2 about (0.4, 0, 0.4).
    srv.request.target.primitives = gafro_msgs::Primitives();
    gafro_msgs::Sphere sphere;
    sphere.center.x = 0.4;
    sphere.center.z = 0.4;
    sphere.radius = 0.2;
    srv.request.target.primitives.spheres.push_back(sphere);
    ASSERT_TRUE(primitive_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.status;
    EXPECT_NEAR((kdl_->pose(srv.response.solution) * Eigen::Vector3d(0, 0, 0.05) - Eigen::Vector3d(0.4, 0, 0.4)).norm(), 0.2, 1e-6);

    // An imaginary sphere (negative radius) is invalid input like every other refusal; a sphere out of reach
    // ends stalled (the README's promise), not at the iteration limit.
    srv.request.target.primitives.spheres[0].radius = -0.2;
    ASSERT_TRUE(primitive_.call(srv));
    EXPECT_FALSE(srv.response.success);
    EXPECT_EQ(srv.response.status.rfind("invalid_input: target: an imaginary sphere", 0), 0u) << srv.response.status;
    srv.request.target.primitives.spheres[0].radius = 0.1;
    srv.request.target.primitives.spheres[0].center.x = 3.0;
    ASSERT_TRUE(primitive_.call(srv));
    EXPECT_EQ(srv.response.status, "stalled");
    EXPECT_LT(srv.response.iterations, 51u * 100u / 2u);

    // Unsupported pairs and ambiguous requests are refused with a reason.
    srv.request.tool = gafro_msgs::Primitives();
    srv.request.tool.planes.push_back(plane);
    ASSERT_TRUE(primitive_.call(srv));
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.status.find("a plane tool onto a sphere target is not supported"), std::string::npos) << srv.response.status;
    srv.request.tool.points.push_back(tool);
    ASSERT_TRUE(primitive_.call(srv));
    EXPECT_NE(srv.response.status.find("tool: expected exactly one primitive, got 2"), std::string::npos) << srv.response.status;
}

TEST_F(InverseKinematicsNode, SolvesPosesPublishedOnItsTopic)
{
    // Received on the spinner's thread, read on this one.
    std::mutex mutex;
    sensor_msgs::JointState::ConstPtr received;
    const ros::Subscriber sub = node_.subscribe<sensor_msgs::JointState>("inverse_kinematics_node/joint_states", 10,
                                                                         [&](const sensor_msgs::JointState::ConstPtr &m) {
                                                                             const std::lock_guard<std::mutex> lock(mutex);
                                                                             received = m;
                                                                         });
    const auto latest = [&] {
        const std::lock_guard<std::mutex> lock(mutex);
        return received;
    };
    const ros::Publisher pub = node_.advertise<geometry_msgs::PoseStamped>("inverse_kinematics_node/target_pose", 1, true);
    const Eigen::Isometry3d target = kdl_->pose(randomConfiguration());
    geometry_msgs::PoseStamped message;
    message.header.frame_id = "panda_link0";
    message.pose = gafro_ros_test::poseMsg(target);
    pub.publish(message);
    sensor_msgs::JointState::ConstPtr solution;
    for (int k = 0; k < 100 && !((solution = latest()) && poseError(kdl_->pose(*solution), target) < 1e-6); ++k)
    {
        ros::Duration(0.05).sleep();
    }
    ASSERT_TRUE(solution);
    EXPECT_LT(poseError(kdl_->pose(*solution), target), 1e-6);
}

TEST_F(InverseKinematicsNode, StillAnswersAfterTenThousandMalformedMessages)
{
    const ros::Publisher states = node_.advertise<sensor_msgs::JointState>("joint_states", 100);
    const ros::Publisher poses = node_.advertise<geometry_msgs::PoseStamped>("inverse_kinematics_node/target_pose", 100);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    int refused = 0;
    for (int k = 0; k < 10000; ++k)
    {
        gafro_msgs::SolveInverseKinematics srv;
        srv.request.target.pose.orientation.w = 1;
        switch (k % 8)
        {
            case 0:
                srv.request.target.pose.position.x = nan;
                break;
            case 1:
                srv.request.target.pose.orientation.w = 0;  // the zero quaternion
                break;
            case 2:
                srv.request.target.header.frame_id = "frame_" + std::to_string(k);
                break;
            case 3:
                srv.request.seed.name = { "not_a_joint" };
                srv.request.seed.position = { 0.0 };
                break;
            case 4:
                srv.request.seed.name.assign(5000, "panda_joint1");  // oversized
                srv.request.seed.position.assign(5000, 0.0);
                break;
            case 5:
                srv.request.seed.name = joints;
                srv.request.seed.position = { 0.0 };  // lengths differ
                break;
            case 6: {
                sensor_msgs::JointState bad;
                bad.name = joints;
                bad.position.assign(7, nan);
                states.publish(bad);
                geometry_msgs::PoseStamped p;
                p.pose.position.y = nan;
                poses.publish(p);
                srv.request.target.pose.orientation.w = nan;
                break;
            }
            default:
                srv.request.target.pose.position.z = std::numeric_limits<double>::infinity();
        }
        ASSERT_TRUE(pose_.call(srv)) << "call " << k;
        refused += srv.response.success ? 0 : 1;
        EXPECT_TRUE(std::isinf(srv.response.residual)) << srv.response.status;
        if (k % 100 == 0)
        {
            // Primitive requests: oversized, empty, NaN.
            gafro_msgs::ReachPrimitive reach;
            reach.request.tool.points.resize(1);
            if (k % 300 == 0)
            {
                reach.request.target.primitives.spheres.resize(2000);
            }
            else if (k % 300 == 100)
            {
                reach.request.target.primitives.points.resize(1);
                reach.request.target.primitives.points[0].position.x = nan;
            }
            ASSERT_TRUE(primitive_.call(reach));
            EXPECT_FALSE(reach.response.success);
            EXPECT_EQ(reach.response.status.rfind("invalid_input: ", 0), 0u) << reach.response.status;
        }
    }
    EXPECT_EQ(refused, 10000);
    // Still correct.
    const Eigen::Isometry3d target = kdl_->pose(randomConfiguration());
    gafro_msgs::SolveInverseKinematics srv;
    srv.request.target.pose = gafro_ros_test::poseMsg(target);
    ASSERT_TRUE(pose_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.status;
    EXPECT_LT(poseError(kdl_->pose(srv.response.solution), target), 1e-6);
}

int main(int argc, char **argv)
{
    testing::InitGoogleTest(&argc, argv);
    ros::init(argc, argv, "test_inverse_kinematics_node");
    ros::AsyncSpinner spinner(1);
    spinner.start();
    return RUN_ALL_TESTS();
}
