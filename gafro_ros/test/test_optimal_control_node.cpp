// The optimal-control node end to end on the Panda: a reaching motion of the tool centre point onto a point near the
// ready pose, checked with Orocos KDL's forward kinematics and urdfdom's limits on the same URDF (the tool at the end,
// positions, torques, times); the same target given in another tf frame; malformed requests refused with a status;
// and the simulated robot under model predictive control: joint_states at the control rate, the tool approaching the
// target.
#include "kdl_frame.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <gafro_msgs/PlanReachingMotion.h>
#include <gafro_msgs/PrimitivesStamped.h>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <limits>
#include <mutex>
#include <numbers>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <urdf_parser/urdf_parser.h>

namespace
{
    const std::vector<std::string> joints = { "panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                                              "panda_joint5", "panda_joint6", "panda_joint7" };
    /// franka_ros's ready pose, the group state of gafro/robots/panda.srdf where the node starts.
    const std::vector<double> ready = { 0.0, -std::numbers::pi / 4, 0.0, -3 * std::numbers::pi / 4, 0.0, std::numbers::pi / 2, std::numbers::pi / 4 };
    const char *const service = "optimal_control_node/plan_reaching_motion";

    /// The Panda's chain to its tool centre point by KDL, and its joints' limits by urdfdom.
    class Panda
    {
      public:
        explicit Panda(const std::string &urdf)
        {
            KDL::Tree tree;
            EXPECT_TRUE(kdl_parser::treeFromFile(urdf, tree));
            EXPECT_TRUE(tree.getChain("panda_link0", "panda_hand_tcp", chain_));
            const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf);
            EXPECT_TRUE(model != nullptr);
            for (const std::string &name : joints)
            {
                const urdf::JointConstSharedPtr joint = model ? model->getJoint(name) : nullptr;
                EXPECT_TRUE(joint && joint->limits) << name;
                if (!joint || !joint->limits)
                {
                    lower.push_back(-1e9);
                    upper.push_back(1e9);
                    effort.push_back(1e9);
                    continue;
                }
                // The node's default (~use_soft_limits): the safety controller's soft range within the limits.
                lower.push_back(joint->safety ? std::max(joint->limits->lower, joint->safety->soft_lower_limit) : joint->limits->lower);
                upper.push_back(joint->safety ? std::min(joint->limits->upper, joint->safety->soft_upper_limit) : joint->limits->upper);
                effort.push_back(joint->limits->effort);
            }
        }

        /// The tool centre point (the origin of panda_hand_tcp) in panda_link0 for the positions of `joints`.
        Eigen::Vector3d tool(const std::vector<double> &q) const
        {
            KDL::JntArray positions(7);
            for (unsigned i = 0; i < 7 && i < q.size(); ++i)
            {
                positions(i) = q[i];
            }
            KDL::ChainFkSolverPos_recursive fk(chain_);
            KDL::Frame f;
            fk.JntToCart(positions, f);
            return gafro_ros_test::toIsometry(f).translation();
        }

        /// The same for a JointState naming the joints in any order.
        Eigen::Vector3d tool(const sensor_msgs::JointState &state) const
        {
            std::vector<double> q;
            for (const std::string &name : joints)
            {
                const auto at = std::find(state.name.begin(), state.name.end(), name);
                EXPECT_NE(at, state.name.end()) << name;
                q.push_back(at == state.name.end() ? 0.0 : state.position[static_cast<std::size_t>(at - state.name.begin())]);
            }
            return tool(q);
        }

        std::vector<double> lower, upper, effort;

      private:
        KDL::Chain chain_;
    };

    /// A request that brings the tool centre point onto a point target in `frame`, the rest at the defaults.
    gafro_msgs::PlanReachingMotion pointOntoPoint(const Eigen::Vector3d &target, const std::string &frame = "")
    {
        gafro_msgs::PlanReachingMotion srv;
        srv.request.target.header.frame_id = frame;
        gafro_msgs::Point point;
        point.position.x = target.x();
        point.position.y = target.y();
        point.position.z = target.z();
        srv.request.target.primitives.points.push_back(point);
        srv.request.tool.points.push_back(gafro_msgs::Point());
        return srv;
    }

    class OptimalControlNode : public testing::Test
    {
      protected:
        void SetUp() override
        {
            std::string urdf;
            ros::NodeHandle("~").getParam("urdf", urdf);
            panda_ = std::make_unique<Panda>(urdf);
            ASSERT_TRUE(ros::service::waitForService(service, ros::Duration(30)));
            plan_ = node_.serviceClient<gafro_msgs::PlanReachingMotion>(service, true);
        }

        /// The tool centre point at the ready pose.
        Eigen::Vector3d readyTool() const
        {
            return panda_->tool(ready);
        }

        ros::NodeHandle node_;
        std::unique_ptr<Panda> panda_;
        ros::ServiceClient plan_;
    };
}  // namespace

TEST_F(OptimalControlNode, PlansAReachWithinTheLimits)
{
    // nodes 0 and dt 0: the defaults, 100 intervals of 0.01 s; the start empty: the robot's state, at rest at ready.
    const Eigen::Vector3d target = readyTool() + Eigen::Vector3d(0.1, -0.05, -0.1);
    gafro_msgs::PlanReachingMotion srv = pointOntoPoint(target);
    ASSERT_TRUE(plan_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.status;
    EXPECT_EQ(srv.response.status.find(':'), std::string::npos) << srv.response.status;
    EXPECT_GT(srv.response.iterations, 0u);
    EXPECT_TRUE(std::isfinite(srv.response.cost));
    const trajectory_msgs::JointTrajectory &trajectory = srv.response.trajectory;
    EXPECT_EQ(trajectory.joint_names, joints);
    ASSERT_EQ(trajectory.points.size(), 101u);
    for (std::size_t k = 0; k < trajectory.points.size(); ++k)
    {
        const trajectory_msgs::JointTrajectoryPoint &point = trajectory.points[k];
        ASSERT_EQ(point.positions.size(), 7u) << k;
        ASSERT_EQ(point.velocities.size(), 7u) << k;
        EXPECT_NEAR(point.time_from_start.toSec(), 0.01 * static_cast<double>(k), 1e-9) << k;
        if (k > 0)
        {
            const double step = (point.time_from_start - trajectory.points[k - 1].time_from_start).toSec();
            EXPECT_GT(step, 0.0) << k;
            EXPECT_NEAR(step, 0.01, 2e-9) << k;
        }
        // The last point ends the horizon: no torque acts from it.
        ASSERT_EQ(point.effort.size(), k + 1 < trajectory.points.size() ? 7u : 0u) << k;
        ASSERT_EQ(point.accelerations.size(), point.effort.size()) << k;
        for (std::size_t i = 0; i < 7; ++i)
        {
            EXPECT_GE(point.positions[i], panda_->lower[i]) << "point " << k << ", " << joints[i];
            EXPECT_LE(point.positions[i], panda_->upper[i]) << "point " << k << ", " << joints[i];
            if (!point.effort.empty())
            {
                EXPECT_LE(std::abs(point.effort[i]), panda_->effort[i] + 1e-9) << "point " << k << ", " << joints[i];
            }
        }
    }
    for (std::size_t i = 0; i < 7; ++i)
    {
        EXPECT_NEAR(trajectory.points.front().positions[i], ready[i], 1e-12) << joints[i];
        EXPECT_EQ(trajectory.points.front().velocities[i], 0.0) << joints[i];
    }
    const Eigen::Vector3d end = panda_->tool(trajectory.points.back().positions);
    EXPECT_LT((end - target).norm(), 1e-4) << "the tool ends at " << end.transpose() << ", the target is " << target.transpose();
    EXPECT_LE(srv.response.residual, 1e-4);
    EXPECT_NEAR(srv.response.residual, (end - target).norm(), 1e-8);
    ASSERT_EQ(srv.response.tool_at_end.primitives.points.size(), 1u);
    const geometry_msgs::Point &tool_at_end = srv.response.tool_at_end.primitives.points[0].position;
    EXPECT_LT((Eigen::Vector3d(tool_at_end.x, tool_at_end.y, tool_at_end.z) - end).norm(), 1e-8);
    EXPECT_EQ(srv.response.tool_at_end.header.frame_id, "panda_link0");
}

TEST_F(OptimalControlNode, TakesTargetsInAnyTfFrame)
{
    // The frame "table" of optimal_control_node.test: at (0.2, -0.1, 0.05) in panda_link0, turned by 0.7 rad about z.
    const Eigen::Isometry3d table = Eigen::Translation3d(0.2, -0.1, 0.05) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d target = readyTool() + Eigen::Vector3d(0.05, 0.1, -0.05);
    gafro_msgs::PlanReachingMotion in_table = pointOntoPoint(table.inverse() * target, "table");
    // The listener needs a moment to receive the transform.
    for (int attempt = 0; attempt < 50; ++attempt)
    {
        ASSERT_TRUE(plan_.call(in_table));
        if (in_table.response.status.rfind("transform_error", 0) != 0)
        {
            break;
        }
        ros::Duration(0.1).sleep();
    }
    ASSERT_TRUE(in_table.response.success) << in_table.response.status;
    gafro_msgs::PlanReachingMotion in_root = pointOntoPoint(target, "panda_link0");
    ASSERT_TRUE(plan_.call(in_root));
    ASSERT_TRUE(in_root.response.success) << in_root.response.status;
    const auto &a = in_table.response.trajectory.points;
    const auto &b = in_root.response.trajectory.points;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
    {
        for (std::size_t i = 0; i < 7; ++i)
        {
            EXPECT_NEAR(a[k].positions[i], b[k].positions[i], 1e-6) << "point " << k << ", " << joints[i];
        }
    }
    EXPECT_LT((panda_->tool(a.back().positions) - target).norm(), 1e-4);
}

TEST_F(OptimalControlNode, RefusesMalformedRequestsWithAStatus)
{
    using Request = gafro_msgs::PlanReachingMotion::Request;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case
    {
        const char *what;
        std::function<void(Request &)> change;
        const char *status;
    };
    const std::vector<Case> cases = {
        { "two target primitives", [](Request &r) { r.target.primitives.points.push_back(r.target.primitives.points[0]); },
          "invalid_input: target.primitives: expected exactly one primitive, got 2" },
        { "no target primitive", [](Request &r) { r.target.primitives.points.clear(); },
          "invalid_input: target.primitives: expected exactly one primitive, got 0" },
        { "a NaN target", [nan](Request &r) { r.target.primitives.points[0].position.x = nan; }, "invalid_input: target.primitives: " },
        { "an unknown frame", [](Request &r) { r.target.header.frame_id = "no_such_frame"; }, "transform_error: unknown frame 'no_such_frame'" },
        { "5000 nodes", [](Request &r) { r.nodes = 5000; }, "invalid_input: nodes: 5000" },
        { "a negative time step", [](Request &r) { r.dt = -0.01; }, "invalid_input: dt: -0.01" },
        { "a time step of 0.5 s", [](Request &r) { r.dt = 0.5; }, "invalid_input: dt: 0.5" },
        { "a NaN time step", [nan](Request &r) { r.dt = nan; }, "invalid_input: dt: nan" },
        { "100000 iterations", [](Request &r) { r.max_iterations = 100000; }, "invalid_input: max_iterations: 100000" },
        { "wrong joint names in the start",
          [](Request &r) {
              r.start.name = { "not_a_joint" };
              r.start.position = { 0.0 };
          },
          "invalid_input: start: sensor_msgs/JointState: no position for joint 'panda_joint1'" },
        { "a start outside the limits",
          [](Request &r) {
              r.start.name = joints;
              r.start.position = ready;
              r.start.position[3] = 0.5;
          },
          "invalid_input: start: joint 'panda_joint4' at 0.5 is outside its limits" },
        { "start velocities of the wrong length",
          [](Request &r) {
              r.start.name = joints;
              r.start.position = ready;
              r.start.velocity = { 0.0 };
          },
          "invalid_input: start: name[] has 7 entries and velocity[] 1" },
        { "an oversized start",
          [](Request &r) {
              r.start.name.assign(5000, "panda_joint1");
              r.start.position.assign(5000, 0.0);
          },
          "invalid_input: start: 5000 joints, more than the 1024" },
        { "an unsupported pair",
          [](Request &r) {
              r.tool.points.clear();
              gafro_msgs::Plane plane;
              plane.normal.z = 1;
              r.tool.planes.push_back(plane);
          },
          "invalid_input: a plane tool onto a point target is not supported" },
        { "two tools", [](Request &r) { r.tool.points.push_back(gafro_msgs::Point()); },
          "invalid_input: tool: expected exactly one primitive, got 2" },
        { "an imaginary sphere",
          [](Request &r) {
              gafro_msgs::Sphere sphere;
              sphere.center = r.target.primitives.points[0].position;
              sphere.radius = -0.1;
              r.target.primitives.points.clear();
              r.target.primitives.spheres.push_back(sphere);
          },
          "invalid_input: target: an imaginary sphere" },
    };
    const Eigen::Vector3d target = readyTool() + Eigen::Vector3d(0.1, 0.0, -0.1);
    for (const Case &c : cases)
    {
        gafro_msgs::PlanReachingMotion srv = pointOntoPoint(target);
        c.change(srv.request);
        ASSERT_TRUE(plan_.call(srv)) << c.what;
        EXPECT_FALSE(srv.response.success) << c.what;
        EXPECT_EQ(srv.response.status.rfind(c.status, 0), 0u) << c.what << ": " << srv.response.status;
        EXPECT_TRUE(srv.response.trajectory.points.empty()) << c.what;
        EXPECT_TRUE(std::isinf(srv.response.residual)) << c.what;
        EXPECT_EQ(srv.response.iterations, 0u) << c.what;
    }
    // Still correct, and a request's own horizon: 50 intervals of 0.02 s.
    gafro_msgs::PlanReachingMotion srv = pointOntoPoint(target);
    srv.request.nodes = 50;
    srv.request.dt = 0.02;
    ASSERT_TRUE(plan_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.status;
    ASSERT_EQ(srv.response.trajectory.points.size(), 51u);
    EXPECT_NEAR(srv.response.trajectory.points.back().time_from_start.toSec(), 1.0, 1e-9);
    EXPECT_LT((panda_->tool(srv.response.trajectory.points.back().positions) - target).norm(), 1e-4);
}

// Last: the robot moves from here on. Before a target it rests at ready, its state streamed at ~control_rate (100 Hz
// by default); a target on ~target sets the controller going, and the tool approaches it while the stream keeps its rate.
TEST_F(OptimalControlNode, SimulatesTheRobotUnderModelPredictiveControl)
{
    std::mutex mutex;
    std::vector<std::pair<ros::WallTime, sensor_msgs::JointState>> received;
    const ros::Subscriber sub = node_.subscribe<sensor_msgs::JointState>("joint_states", 1000, [&](const sensor_msgs::JointState::ConstPtr &m) {
        const std::lock_guard<std::mutex> lock(mutex);
        received.emplace_back(ros::WallTime::now(), *m);
    });
    // The rate of the stream over two seconds from `from`, by the stamps the node gives its messages when it steps
    // (so that a delivery delayed or bunched by the load of the machine does not count); a timer of 100 Hz on a busy
    // machine may skip a period now and then, hence the band of 30 %.
    const auto rateOver = [&](const ros::Time &from) {
        const std::lock_guard<std::mutex> lock(mutex);
        const long count = std::count_if(received.begin(), received.end(), [&](const auto &r) {
            return r.second.header.stamp >= from && r.second.header.stamp < from + ros::Duration(2.0);
        });
        return static_cast<double>(count) / 2.0;
    };
    const auto latest = [&] {
        const std::lock_guard<std::mutex> lock(mutex);
        return received.empty() ? sensor_msgs::JointState() : received.back().second;
    };
    for (int k = 0; k < 100 && latest().name.empty(); ++k)
    {
        ros::WallDuration(0.05).sleep();
    }
    ASSERT_FALSE(latest().name.empty()) << "no joint_states within 5 s";
    const ros::Time resting = ros::Time::now();
    ros::WallDuration(2.2).sleep();
    const double at_rest = rateOver(resting);
    EXPECT_GE(at_rest, 70.0) << "joint_states per second at 100 Hz, at rest";
    EXPECT_LE(at_rest, 130.0) << "joint_states per second at 100 Hz, at rest";
    const sensor_msgs::JointState before = latest();
    EXPECT_EQ(before.name.size(), 9u) << "every moving joint of the Panda: the arm's and the fingers'";
    const Eigen::Vector3d start = panda_->tool(before);
    EXPECT_LT((start - readyTool()).norm(), 1e-9) << "at rest at ready";

    const Eigen::Vector3d target = readyTool() + Eigen::Vector3d(0.1, -0.05, -0.1);
    const ros::Publisher pub = node_.advertise<gafro_msgs::PrimitivesStamped>("optimal_control_node/target", 1, true);
    gafro_msgs::PrimitivesStamped message = pointOntoPoint(target, "panda_link0").request.target;
    pub.publish(message);
    const ros::WallTime moving = ros::WallTime::now();
    const ros::Time moving_stamp = ros::Time::now();
    const double initial = (start - target).norm();
    double distance = initial;
    for (int k = 0; k < 80 && distance > 0.3 * initial; ++k)
    {
        ros::WallDuration(0.1).sleep();
        distance = (panda_->tool(latest()) - target).norm();
    }
    EXPECT_LT(distance, 0.3 * initial) << "the tool from the target: " << initial << " m at the start, " << distance << " m now";
    while (ros::WallTime::now() < moving + ros::WallDuration(2.2))
    {
        ros::WallDuration(0.05).sleep();
    }
    const double while_moving = rateOver(moving_stamp);
    EXPECT_GE(while_moving, 70.0) << "joint_states per second at 100 Hz, under control";
    EXPECT_LE(while_moving, 130.0) << "joint_states per second at 100 Hz, under control";
    const sensor_msgs::JointState now = latest();
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        const auto at = std::find(now.name.begin(), now.name.end(), joints[i]);
        ASSERT_NE(at, now.name.end()) << joints[i];
        const double q = now.position[static_cast<std::size_t>(at - now.name.begin())];
        EXPECT_GE(q, panda_->lower[i]) << joints[i];
        EXPECT_LE(q, panda_->upper[i]) << joints[i];
    }
}

int main(int argc, char **argv)
{
    testing::InitGoogleTest(&argc, argv);
    ros::init(argc, argv, "test_optimal_control_node");
    ros::AsyncSpinner spinner(1);
    spinner.start();
    return RUN_ALL_TESTS();
}
