// The inverse-kinematics service round trip on loopback beside the same solves in process: median and
// p95 of both, and what the transport adds. Needs a master and a running inverse_kinematics_node for the
// Panda (scripts/run_benchmarks.sh starts them).
#include <algorithm>
#include <chrono>
#include <gafro/urdf.hpp>
#include <gafro_msgs/SolveInverseKinematics.h>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <iomanip>
#include <iostream>
#include <random>
#include <ros/ros.h>

namespace
{
    double percentile(std::vector<double> x, double p)
    {
        std::sort(x.begin(), x.end());
        return x[static_cast<std::size_t>(p * double(x.size() - 1))];
    }
}  // namespace

int main(int argc, char **argv)
{
    ros::init(argc, argv, "gafro_ros_benchmark_service");
    ros::NodeHandle node;
    std::string urdf;
    const bool served = ros::service::waitForService("solve_inverse_kinematics", ros::Duration(30));  // the node has read the parameter
    if (!served || !node.getParam("robot_description", urdf))
    {
        std::cerr << "gafro_ros_benchmark_service: needs robot_description and a running inverse_kinematics_node\n";
        return 1;
    }
    const gafro_ros::ManipulatorSolver solver(gafro::loadSystemFromUrdfString<double>(urdf, "robot_description"), "panda_hand_tcp_joint");
    gafro::InverseKinematicsOptions<double> options;
    options.restarts = 20;  // the node's default
    ros::ServiceClient client = node.serviceClient<gafro_msgs::SolveInverseKinematics>("solve_inverse_kinematics", true);

    std::mt19937 rng(5);
    const int n = 2000;
    std::vector<double> service, local;
    int service_solved = 0, local_solved = 0;
    for (int k = 0; k < n; ++k)
    {
        Eigen::VectorXd q(7);
        for (int i = 0; i < 7; ++i)
        {
            q(i) = std::uniform_real_distribution<double>(solver.getJointLimitsMin()(i), solver.getJointLimitsMax()(i))(rng);
        }
        const gafro::Motor<double> target = solver.getEEMotor(q);
        const Eigen::VectorXd seed = solver.getNeutralConfiguration();

        gafro_msgs::SolveInverseKinematics srv;
        srv.request.target.pose = gafro_ros::toMsg(target);
        srv.request.seed.name = solver.getJointNames();
        srv.request.seed.position.assign(seed.data(), seed.data() + seed.size());
        const auto t0 = std::chrono::steady_clock::now();
        const bool called = client.call(srv);
        const auto t1 = std::chrono::steady_clock::now();
        const gafro_ros::InverseKinematicsSolution s = solver.solve(target, seed, options);
        const auto t2 = std::chrono::steady_clock::now();
        service.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        local.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
        service_solved += called && srv.response.success ? 1 : 0;
        local_solved += s.success() ? 1 : 0;
    }
    // The floor of the transport: requests the node refuses before any solve (a NaN in the pose).
    std::vector<double> refused;
    for (int k = 0; k < n; ++k)
    {
        gafro_msgs::SolveInverseKinematics srv;
        srv.request.target.pose.position.x = std::numeric_limits<double>::quiet_NaN();
        const auto t0 = std::chrono::steady_clock::now();
        client.call(srv);
        refused.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    std::cout << std::fixed << std::setprecision(1) << "inverse kinematics of the Panda, " << n
              << " random reachable poses from the neutral configuration, 20 restarts (the node's default)\n"
              << "  service round trip (persistent connection, loopback): median " << percentile(service, 0.5) << " us, p95 "
              << percentile(service, 0.95) << " us, solved " << 100.0 * service_solved / n << " %\n"
              << "  the same solves in process:                           median " << percentile(local, 0.5) << " us, p95 "
              << percentile(local, 0.95) << " us, solved " << 100.0 * local_solved / n << " %\n"
              << "  the transport adds: median " << percentile(service, 0.5) - percentile(local, 0.5) << " us\n"
              << "  a request refused before any solve (the round trip alone): median " << percentile(refused, 0.5) << " us, p95 "
              << percentile(refused, 0.95) << " us\n";
    return 0;
}
