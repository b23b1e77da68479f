// The headline launch end to end (inverse_kinematics.launch, as roslaunch starts it): the robot's tf exists
// before any request and streams at the configured rate; dragging the interactive marker (feedback messages
// as rviz sends them) moves the tool frame, by tf, to the dragged pose; an unreachable drag leaves the robot
// finite and within its limits with a status saying why and the marker in its warning colour; the menu switches
// to a primitive target; malformed feedback leaves the node serving. Poses come from Orocos KDL on the same URDF,
// limits from urdfdom (the safety controller's soft range where the URDF has one, as the launch asks).
#include "kdl_frame.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <mutex>
#include <optional>
#include <random>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <urdf_parser/urdf_parser.h>
#include <ros/topic.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>
#include <visualization_msgs/InteractiveMarkerInit.h>
#include <visualization_msgs/InteractiveMarkerUpdate.h>

namespace
{
    using Feedback = visualization_msgs::InteractiveMarkerFeedback;

    /// What the test knows of the robot, from KDL and urdfdom: the chain root -> tip, its joints' names and limits.
    struct Robot
    {
        std::string root, tip;
        KDL::Chain chain;
        std::vector<std::string> joints;
        std::vector<double> lower, upper;

        Eigen::Isometry3d pose(const std::vector<double> &q) const
        {
            KDL::JntArray x(chain.getNrOfJoints());
            for (unsigned i = 0; i < chain.getNrOfJoints(); ++i)
            {
                x(i) = q[i];
            }
            KDL::ChainFkSolverPos_recursive fk(chain);
            KDL::Frame f;
            fk.JntToCart(x, f);
            return gafro_ros_test::toIsometry(f);
        }
    };

    Robot loadRobot(const std::string &urdf, const std::string &root, const std::string &tip)
    {
        Robot robot;
        robot.root = root;
        robot.tip = tip;
        KDL::Tree tree;
        EXPECT_TRUE(kdl_parser::treeFromFile(urdf, tree));
        EXPECT_TRUE(tree.getChain(root, tip, robot.chain));
        const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf);
        EXPECT_TRUE(model);
        for (const KDL::Segment &segment : robot.chain.segments)
        {
            if (segment.getJoint().getType() == KDL::Joint::None)
            {
                continue;
            }
            const std::string name = segment.getJoint().getName();
            const urdf::JointConstSharedPtr joint = model->getJoint(name);
            double lower = joint->limits->lower, upper = joint->limits->upper;
            if (joint->safety && joint->safety->soft_lower_limit < joint->safety->soft_upper_limit)
            {
                lower = std::max(lower, joint->safety->soft_lower_limit);
                upper = std::min(upper, joint->safety->soft_upper_limit);
            }
            robot.joints.push_back(name);
            robot.lower.push_back(lower);
            robot.upper.push_back(upper);
        }
        return robot;
    }

    double percentile(std::vector<double> x, double p)
    {
        std::sort(x.begin(), x.end());
        return x[static_cast<std::size_t>(p * static_cast<double>(x.size() - 1) + 0.5)];
    }

    class InteractiveTarget : public testing::Test
    {
      protected:
        static void SetUpTestSuite()
        {
            start_ = ros::WallTime::now();
        }

        void SetUp() override
        {
            ros::NodeHandle parameters("~");
            parameters.getParam("urdf", urdf_);
            parameters.getParam("root", root_);
            parameters.getParam("tip", tip_);
            parameters.param("publish_rate", rate_, 50.0);
            robot_ = std::make_unique<Robot>(loadRobot(urdf_, root_, tip_));
            feedback_ = node_.advertise<Feedback>("inverse_kinematics_node/target_marker/feedback", 100);
            states_ = node_.subscribe<sensor_msgs::JointState>("inverse_kinematics_node/joint_states", 100, [this](const sensor_msgs::JointState::ConstPtr &m) {
                const std::lock_guard<std::mutex> lock(mutex_);
                state_ = m;
                ++state_count_;
            });
            status_ = node_.subscribe<std_msgs::String>("inverse_kinematics_node/status", 10, [this](const std_msgs::String::ConstPtr &m) {
                const std::lock_guard<std::mutex> lock(mutex_);
                status_text_ = m->data;
            });
            solutions_ = node_.subscribe<geometry_msgs::PoseStamped>("inverse_kinematics_node/solution_pose", 1000,
                                                                      [this](const geometry_msgs::PoseStamped::ConstPtr &) { ++solution_count_; });
            updates_ = node_.subscribe<visualization_msgs::InteractiveMarkerUpdate>(
              "inverse_kinematics_node/target_marker/update", 100, [this](const visualization_msgs::InteractiveMarkerUpdate::ConstPtr &m) {
                  const std::lock_guard<std::mutex> lock(mutex_);
                  for (const auto &marker : m->markers)
                  {
                      for (const auto &control : marker.controls)
                      {
                          for (const auto &shape : control.markers)
                          {
                              box_red_ = shape.color.r;
                              box_green_ = shape.color.g;
                          }
                      }
                  }
              });
            // The marker server and its subscriber are up once the node streams its state.
            for (int k = 0; k < 200 && feedback_.getNumSubscribers() == 0; ++k)
            {
                ros::WallDuration(0.05).sleep();
            }
            ASSERT_GT(feedback_.getNumSubscribers(), 0u) << "no one listens on the marker's feedback topic";
            // The marker's updates are not latched: a look published before this client is connected is lost to it.
            for (int k = 0; k < 200 && (updates_.getNumPublishers() == 0 || solutions_.getNumPublishers() == 0); ++k)
            {
                ros::WallDuration(0.05).sleep();
            }
            ASSERT_GT(updates_.getNumPublishers(), 0u);
        }

        sensor_msgs::JointState::ConstPtr state() const
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            return state_;
        }

        std::string status() const
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            return status_text_;
        }

        /// The chain's joint positions in a state message, in the chain's order.
        std::vector<double> chainPositions(const sensor_msgs::JointState &s) const
        {
            std::vector<double> q;
            for (const std::string &name : robot_->joints)
            {
                const auto at = std::find(s.name.begin(), s.name.end(), name);
                EXPECT_NE(at, s.name.end()) << name;
                q.push_back(at == s.name.end() ? 0.0 : s.position[static_cast<std::size_t>(at - s.name.begin())]);
            }
            return q;
        }

        std::vector<double> currentPositions()
        {
            for (int k = 0; k < 100 && !state(); ++k)
            {
                ros::WallDuration(0.02).sleep();
            }
            return state() ? chainPositions(*state()) : std::vector<double>(robot_->joints.size(), 0.0);
        }

        void drag(const Eigen::Isometry3d &pose, const std::string &frame = "", const std::string &marker = "target")
        {
            Feedback f;
            f.header.frame_id = frame.empty() ? root_ : frame;
            f.header.stamp = ros::Time::now();
            f.client_id = "/test";
            f.marker_name = marker;
            f.control_name = "move_x";
            f.event_type = Feedback::POSE_UPDATE;
            f.pose = gafro_ros_test::poseMsg(pose);
            feedback_.publish(f);
        }

        /// The tip's pose in the root frame by tf (the latest), when there is one.
        std::optional<Eigen::Isometry3d> tfPose()
        {
            try
            {
                const geometry_msgs::TransformStamped t = buffer_.lookupTransform(root_, tip_, ros::Time(0));
                Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
                x.translation() = Eigen::Vector3d(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
                x.linear() = Eigen::Quaterniond(t.transform.rotation.w, t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z)
                               .toRotationMatrix();
                return x;
            }
            catch (const tf2::TransformException &)
            {
                return std::nullopt;
            }
        }

        /// Seconds until tf puts the tip at `pose` (1e-4 m, 1e-3 rad), or a negative number after `timeout`.
        double waitForTip(const Eigen::Isometry3d &pose, double timeout, ros::WallTime since)
        {
            const ros::WallTime end = since + ros::WallDuration(timeout);
            while (ros::WallTime::now() < end)
            {
                const auto x = tfPose();
                if (x && (x->translation() - pose.translation()).norm() < 1e-4 &&
                    Eigen::AngleAxisd(x->linear().transpose() * pose.linear()).angle() < 1e-3)
                {
                    return (ros::WallTime::now() - since).toSec();
                }
                ros::WallDuration(0.0005).sleep();
            }
            return -1;
        }

        void expectWithinLimits(const std::vector<double> &q) const
        {
            for (std::size_t i = 0; i < q.size(); ++i)
            {
                EXPECT_TRUE(std::isfinite(q[i])) << robot_->joints[i];
                EXPECT_GE(q[i], robot_->lower[i] - 1e-9) << robot_->joints[i];
                EXPECT_LE(q[i], robot_->upper[i] + 1e-9) << robot_->joints[i];
            }
        }

        /// A configuration near q (each joint moved by up to `reach`), within the limits.
        std::vector<double> near(const std::vector<double> &q, double reach)
        {
            std::vector<double> x = q;
            for (std::size_t i = 0; i < x.size(); ++i)
            {
                x[i] = std::clamp(x[i] + std::uniform_real_distribution<double>(-reach, reach)(rng_), robot_->lower[i] + 0.05, robot_->upper[i] - 0.05);
            }
            return x;
        }

        static ros::WallTime start_;
        ros::NodeHandle node_;
        std::string urdf_, root_, tip_;
        double rate_ = 50;
        std::unique_ptr<Robot> robot_;
        tf2_ros::Buffer buffer_;
        tf2_ros::TransformListener listener_{ buffer_ };
        ros::Publisher feedback_;
        mutable std::mutex mutex_;
        sensor_msgs::JointState::ConstPtr state_;
        int state_count_ = 0;
        std::atomic<int> solution_count_{ 0 };
        std::string status_text_;
        float box_red_ = -1, box_green_ = -1;
        std::mt19937 rng_{ 5 };
        // Last, so destroyed first: a subscriber's destruction waits for its callback in progress on the spinner's
        // threads, which writes the members above (declared before them, a callback could write them destroyed).
        ros::Subscriber states_, status_, solutions_, updates_;
    };

    ros::WallTime InteractiveTarget::start_;
}  // namespace

// Without a request: the tip's tf exists within 5 s of the launch, and the state streams at the rate.
TEST_F(InteractiveTarget, TheRobotIsInTfFromTheStartAndStreams)
{
    bool found = false;
    while (!found && ros::WallTime::now() - start_ < ros::WallDuration(5.0))
    {
        found = static_cast<bool>(tfPose());
        ros::WallDuration(0.01).sleep();
    }
    EXPECT_TRUE(found) << root_ << " -> " << tip_ << " is not in tf within 5 s of the start";
    int before;
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        before = state_count_;
    }
    ros::WallDuration(2.0).sleep();
    int after;
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        after = state_count_;
    }
    const double measured = (after - before) / 2.0;
    std::printf("[ MEASURED ] state stream: %.1f Hz (configured %.0f Hz)\n", measured, rate_);
    EXPECT_GT(measured, 0.8 * rate_);
    EXPECT_LT(measured, 1.2 * rate_ + 2);
    expectWithinLimits(currentPositions());
}

// Fifty drags to reachable poses near the current one: tf shows the tip there, median within 0.2 s.
TEST_F(InteractiveTarget, TheRobotFollowsDrags)
{
    std::vector<double> latencies;
    int missed = 0;
    for (int k = 0; k < 50; ++k)
    {
        const std::vector<double> from = currentPositions();
        const Eigen::Isometry3d target = robot_->pose(near(from, 0.15));
        const ros::WallTime sent = ros::WallTime::now();
        drag(target);
        const double latency = waitForTip(target, 2.0, sent);
        if (latency < 0)
        {
            ++missed;
            latencies.push_back(2.0);
            ADD_FAILURE() << "drag " << k << ": the tip did not reach the pose within 2 s; status: " << status();
        }
        else
        {
            latencies.push_back(latency);
        }
        ros::WallDuration(0.02).sleep();
        expectWithinLimits(currentPositions());
    }
    const double median = percentile(latencies, 0.5), p95 = percentile(latencies, 0.95);
    std::printf("[ MEASURED ] drag to follow (tf): median %.1f ms, p95 %.1f ms, max %.1f ms over %zu drags, %d missed\n", 1e3 * median, 1e3 * p95,
                1e3 * *std::max_element(latencies.begin(), latencies.end()), latencies.size(), missed);
    EXPECT_LT(median, 0.2);
    EXPECT_LE(missed, 1);
}

// A drag streamed at about 1 kHz along a path: the node solves as fast as it can, latest wins, and ends at the last pose.
TEST_F(InteractiveTarget, AStreamedDragEndsAtItsLastPose)
{
    const std::vector<double> from = currentPositions();
    std::vector<double> to = near(from, 0.3);
    const int count = 200;
    const int solutions_before = solution_count_;
    const ros::WallTime started = ros::WallTime::now();
    Eigen::Isometry3d last;
    for (int k = 1; k <= count; ++k)
    {
        std::vector<double> q(from.size());
        for (std::size_t i = 0; i < q.size(); ++i)
        {
            q[i] = from[i] + (to[i] - from[i]) * k / count;
        }
        last = robot_->pose(q);
        drag(last);
        ros::WallDuration(0.001).sleep();
    }
    const double streamed = (ros::WallTime::now() - started).toSec();
    const double latency = waitForTip(last, 2.0, ros::WallTime::now());
    const int solved = solution_count_ - solutions_before;
    std::printf("[ MEASURED ] streamed drag: %d poses in %.2f s, %d solved (%.0f solves/s), the last reached %.1f ms after the stream ended\n", count,
                streamed, solved, solved / streamed, 1e3 * latency);
    EXPECT_GE(latency, 0.0) << "the last pose of the drag was not reached; status: " << status();
    EXPECT_GT(solved, count / 4) << "the node solved too few of the dragged poses";
}

// Out of reach: the robot stays finite within its limits, the status says why, the marker turns its warning colour.
TEST_F(InteractiveTarget, AnUnreachableDragSaysWhy)
{
    Eigen::Isometry3d far = robot_->pose(currentPositions());
    far.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
    drag(far);
    std::string s;
    for (int k = 0; k < 200 && (s = status()).find("out of reach") == std::string::npos; ++k)
    {
        ros::WallDuration(0.01).sleep();
    }
    EXPECT_EQ(s.rfind("pose target: stalled: out of reach", 0), 0u) << s;
    const auto box = [this] {
        const std::lock_guard<std::mutex> lock(mutex_);
        return std::make_pair(box_red_, box_green_);
    };
    for (int k = 0; k < 200 && box().first != 1.0f; ++k)
    {
        ros::WallDuration(0.01).sleep();
    }
    expectWithinLimits(currentPositions());
    EXPECT_FLOAT_EQ(box().first, 1.0f) << "the marker's box is not in its warning colour";
    EXPECT_LT(box().second, 0.6f);
    // Back within reach: the colour and the status return.
    const Eigen::Isometry3d back = robot_->pose(near(currentPositions(), 0.0));
    drag(back);
    EXPECT_GE(waitForTip(back, 2.0, ros::WallTime::now()), 0.0) << status();
    for (int k = 0; k < 200 && box().first != 0.2f; ++k)
    {
        ros::WallDuration(0.01).sleep();
    }
    EXPECT_EQ(status().rfind("pose target: converged", 0), 0u) << status();
    EXPECT_LT(box().first, 0.5f) << "the marker's box kept its warning colour";
}

// A thousand malformed feedback messages (NaN, zero and non-finite quaternions, unknown frames and markers),
// then a drag that is followed.
TEST_F(InteractiveTarget, MalformedFeedbackLeavesTheNodeServing)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Eigen::Isometry3d here = robot_->pose(currentPositions());
    for (int k = 0; k < 1000; ++k)
    {
        Feedback f;
        f.client_id = "/test";
        f.header.frame_id = root_;
        f.marker_name = "target";
        f.event_type = Feedback::POSE_UPDATE;
        f.pose = gafro_ros_test::poseMsg(here);
        switch (k % 6)
        {
            case 0:
                f.pose.position.x = nan;
                break;
            case 1:
                f.pose.orientation = geometry_msgs::Quaternion();
                f.pose.orientation.w = 0;
                break;
            case 2:
                f.header.frame_id = "no_frame_" + std::to_string(k);
                break;
            case 3:
                f.marker_name = "not_a_marker";
                break;
            case 4:
                f.pose.orientation.w = std::numeric_limits<double>::infinity();
                break;
            default:
                f.event_type = static_cast<std::uint8_t>(200 + k % 50);  // no such event
                f.menu_entry_id = static_cast<std::uint32_t>(k);
        }
        feedback_.publish(f);
        if (k % 100 == 0)
        {
            ros::WallDuration(0.01).sleep();
        }
    }
    ros::WallDuration(0.5).sleep();
    expectWithinLimits(currentPositions());
    // A non-unit quaternion is the rotation it stands for (normalised).
    const Eigen::Isometry3d target = robot_->pose(near(currentPositions(), 0.1));
    Feedback f;
    f.client_id = "/test";
    f.header.frame_id = root_;
    f.marker_name = "target";
    f.event_type = Feedback::POSE_UPDATE;
    f.pose = gafro_ros_test::poseMsg(target);
    f.pose.orientation.x *= 3;
    f.pose.orientation.y *= 3;
    f.pose.orientation.z *= 3;
    f.pose.orientation.w *= 3;
    feedback_.publish(f);
    EXPECT_GE(waitForTip(target, 2.0, ros::WallTime::now()), 0.0) << "the node no longer follows drags; status: " << status();
    // A NaN drag's status says that it was ignored and why.
    Feedback bad = f;
    bad.pose.position.y = nan;
    feedback_.publish(bad);
    std::string s;
    for (int k = 0; k < 100 && (s = status()).rfind("invalid_input: feedback ignored", 0) != 0; ++k)
    {
        ros::WallDuration(0.01).sleep();
    }
    EXPECT_EQ(s.rfind("invalid_input: feedback ignored: ", 0), 0u) << s;
}

// The menu's "point onto sphere": the tip's origin goes onto the sphere of radius ~target_radius about the marker.
TEST_F(InteractiveTarget, TheMenuSwitchesToASphereTarget)
{
    // The menu's entries as the server publishes them in full.
    visualization_msgs::InteractiveMarkerInit::ConstPtr init =
      ros::topic::waitForMessage<visualization_msgs::InteractiveMarkerInit>("inverse_kinematics_node/target_marker/update_full", node_, ros::Duration(5));
    ASSERT_TRUE(init);
    ASSERT_EQ(init->markers.size(), 1u);
    std::uint32_t sphere = 0, pose = 0;
    // Titles carry the check state: "[x] pose", "[ ] point onto sphere".
    const auto is = [](const std::string &title, const std::string &name) {
        return title.size() >= name.size() && title.compare(title.size() - name.size(), name.size(), name) == 0;
    };
    for (const auto &entry : init->markers[0].menu_entries)
    {
        sphere = is(entry.title, "] point onto sphere") ? entry.id : sphere;
        pose = is(entry.title, "] pose") ? entry.id : pose;
    }
    ASSERT_NE(sphere, 0u);
    Feedback select;
    // One client: the server drops feedback from a second client within a second of the first's.
    select.client_id = "/test";
    select.header.frame_id = root_;
    select.marker_name = "target";
    select.event_type = Feedback::MENU_SELECT;
    select.menu_entry_id = sphere;
    feedback_.publish(select);
    ros::WallDuration(0.2).sleep();
    // A centre 0.05 m from the tip: the tip moves onto the sphere of radius 0.1 about it.
    Eigen::Isometry3d marker = robot_->pose(currentPositions());
    marker.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
    drag(marker);
    double distance = 0;
    for (int k = 0; k < 200 && std::abs((distance = (robot_->pose(currentPositions()).translation() - marker.translation()).norm()) - 0.1) > 1e-6; ++k)
    {
        ros::WallDuration(0.01).sleep();
    }
    EXPECT_NEAR(distance, 0.1, 1e-6);
    EXPECT_EQ(status().rfind("point onto sphere target: converged", 0), 0u) << status();
    // Every client (a late rviz) sees the marker where it was dragged.
    const auto full =
      ros::topic::waitForMessage<visualization_msgs::InteractiveMarkerInit>("inverse_kinematics_node/target_marker/update_full", node_, ros::Duration(5));
    ASSERT_TRUE(full);
    ASSERT_EQ(full->markers.size(), 1u);
    EXPECT_NEAR(full->markers[0].pose.position.x, marker.translation().x(), 1e-9);
    EXPECT_NEAR(full->markers[0].pose.position.z, marker.translation().z(), 1e-9);
    // Back to poses.
    select.menu_entry_id = pose;
    feedback_.publish(select);
    ros::WallDuration(0.2).sleep();
}

int main(int argc, char **argv)
{
    testing::InitGoogleTest(&argc, argv);
    ros::init(argc, argv, "interactive_target_test");
    ros::AsyncSpinner spinner(2);
    spinner.start();
    return RUN_ALL_TESTS();
}
