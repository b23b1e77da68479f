// The reaching tasks of the inverse-kinematics tutorials (inverse_kinematics and inverse_kinematics_<tool>_<target>):
// each target is placed by the tool at a random configuration (seed 7), each solve starts from the Panda's "ready"
// configuration with the default options, and the solution is verified without gafro's kinematics, with the
// Panda's Denavit-Hartenberg chain (Eigen only) and Euclidean geometry; the costs are checked against central
// differences at the start.
#include "panda_dh_reference.hpp"

#include <gafro/optimization.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

using namespace gafro;
using gafro_test::pandaDhPose;

namespace
{
    using Robot = FrankaEmikaRobot<double>;
    using Vector7 = Robot::Vector;

    const Robot &robot()
    {
        static const Robot r;
        return r;
    }

    template <class A, class B>
    double maxAbsDiff(const A &a, const B &b)
    {
        return (a - b).cwiseAbs().maxCoeff();
    }

    Vector7 ready()
    {
        constexpr double pi = std::numbers::pi;
        return (Vector7() << 0.0, -0.25 * pi, 0.0, -0.75 * pi, 0.0, 0.5 * pi, 0.25 * pi).finished();
    }

    /// The configuration whose end-effector pose places the targets.
    Vector7 reference()
    {
        return robot().getRandomConfiguration(std::uint64_t(7));
    }

    double distanceFromLine(const Eigen::Vector3d &x, const Eigen::Vector3d &a, const Eigen::Vector3d &d)
    {
        const Eigen::Vector3d offset = x - a;
        return (offset - d * d.dot(offset)).norm();
    }

    /// The Jacobian of a cost against central differences of its residual.
    template <class Cost>
    double jacobianError(const Cost &cost, const Vector7 &q)
    {
        const double h = 1e-6;
        typename Cost::Jacobian fd;
        for (int i = 0; i < 7; ++i)
        {
            fd.col(i) = (cost.getError(q + h * Vector7::Unit(i)) - cost.getError(q - h * Vector7::Unit(i))) / (2.0 * h);
        }
        return maxAbsDiff(cost.getJacobian(q), fd);
    }

    /// Solves the task from ready and checks what every task shares; returns the DH pose of the solution.
    template <class Tool, class Target>
    Eigen::Isometry3d solveTask(const Tool &tool, const Target &target)
    {
        const SingleManipulatorTarget<double, 7, Tool, Target> cost(robot(), tool, target);
        EXPECT_LT(cost.getError(reference()).norm(), 1e-9) << "the target is reachable: the residual is zero at the reference";
        EXPECT_LT(jacobianError(cost, ready()), 1e-6);
        const InverseKinematicsResult<double, 7> result = solveInverseKinematics(robot(), cost, ready());
        EXPECT_TRUE(result.converged()) << toString(result.status);
        EXPECT_NEAR(result.residual, cost.getError(result.q).norm(), 1e-15);
        EXPECT_TRUE((result.q.array() >= robot().getJointLimitsMin().array()).all() && (result.q.array() <= robot().getJointLimitsMax().array()).all());
        const Eigen::Isometry3d pose = pandaDhPose(result.q);
        EXPECT_LT(maxAbsDiff(robot().getEEMotor(result.q).toTransformationMatrix(), pose.matrix()), 1e-6);
        return pose;
    }

    const Eigen::Vector3d tool_offset(0.0, 0.0, 0.05);  // the tool point, 5 cm beyond the TCP
    const Point<double> tool_point(tool_offset);
    const Line<double> gripper_axis(Point<double>(0.0, 0.0, 0.0), Point<double>(0.0, 0.0, 0.1));  // the tool z axis

    /// Where the end-effector motor at q puts a point of the end-effector frame (the targets are placed as the
    /// tutorials place them; the solutions are verified with the DH chain).
    Eigen::Vector3d placed(const Vector7 &q, const Eigen::Vector3d &x)
    {
        return robot().getEEMotor(q).apply(Point<double>(x)).getEuclideanPoint();
    }

    Eigen::Vector3d referencePoint()
    {
        return placed(reference(), tool_offset);
    }
}  // namespace

TEST(PandaReachingTasks, PoseFromReady)
{
    const Motor<double> target = robot().getEEMotor(reference());
    const Eigen::Matrix4d T = pandaDhPose(reference()).matrix();
    EXPECT_LT(maxAbsDiff(target.toTransformationMatrix(), T), 1e-6);
    const SingleManipulatorMotorCost<double, 7> cost(robot(), target);
    // The residual at the start is the twist whose matrix exponential is T^-1 M(q0); its rotational part has the
    // length of the rotation angle between the frames; the value is 0.5 |r|^2.
    const Vector7 q0 = ready();
    const Eigen::Matrix<double, 6, 1> r = cost.getError(q0);
    const Eigen::Vector3d w = ScrewLayout<double>::angular(r), v = ScrewLayout<double>::linear(r);
    Eigen::Matrix4d twist = Eigen::Matrix4d::Zero();
    twist.topLeftCorner<3, 3>() << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    twist.topRightCorner<3, 1>() = v;
    const Eigen::Matrix4d start = pandaDhPose(q0).matrix();
    EXPECT_LT(maxAbsDiff(Eigen::Matrix4d(twist.exp()), Eigen::Matrix4d(T.inverse() * start)), 1e-6);
    EXPECT_NEAR(w.norm(), Eigen::AngleAxisd(Eigen::Matrix3d(T.topLeftCorner<3, 3>().transpose() * start.topLeftCorner<3, 3>())).angle(), 1e-6);
    EXPECT_NEAR(cost.getValue(q0), 0.5 * r.squaredNorm(), 1e-15);
    // The gradient against central differences of the value, the Jacobian against those of the residual, the
    // Gauss-Newton Hessian J^T J against the finite-difference Jacobian.
    const double h = 1e-6;
    Vector7 gradient;
    SingleManipulatorMotorCost<double, 7>::Jacobian jacobian;
    for (int i = 0; i < 7; ++i)
    {
        gradient(i) = (cost.getValue(q0 + h * Vector7::Unit(i)) - cost.getValue(q0 - h * Vector7::Unit(i))) / (2.0 * h);
        jacobian.col(i) = (cost.getError(q0 + h * Vector7::Unit(i)) - cost.getError(q0 - h * Vector7::Unit(i))) / (2.0 * h);
    }
    EXPECT_LT(maxAbsDiff(cost.getGradient(q0), gradient), 1e-6);
    EXPECT_LT(maxAbsDiff(cost.getJacobian(q0), jacobian), 1e-6);
    EXPECT_LT(maxAbsDiff(cost.getHessian(q0), Eigen::Matrix<double, 7, 7>(jacobian.transpose() * jacobian)), 1e-6);

    // Solved from ready: the DH pose at the solution is the target.
    const InverseKinematicsResult<double, 7> result = solveInverseKinematics(robot(), cost, q0);
    ASSERT_TRUE(result.converged()) << toString(result.status);
    EXPECT_NEAR(result.residual, cost.getError(result.q).norm(), 1e-15);
    const Eigen::Matrix4d solution = pandaDhPose(result.q).matrix();
    EXPECT_LT(maxAbsDiff(solution, T), 1e-6);
    EXPECT_LT((solution.topRightCorner<3, 1>() - T.topRightCorner<3, 1>()).norm(), 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(Eigen::Matrix3d(T.topLeftCorner<3, 3>().transpose() * solution.topLeftCorner<3, 3>())).angle(), 1e-6);
    EXPECT_LT(maxAbsDiff(robot().getEEMotor(result.q).toTransformationMatrix(), solution), 1e-6);
    EXPECT_TRUE((result.q.array() >= robot().getJointLimitsMin().array()).all() && (result.q.array() <= robot().getJointLimitsMax().array()).all());
}

TEST(PandaReachingTasks, PointOntoPoint)
{
    const Eigen::Vector3d x = referencePoint();
    const Point<double> target(x);
    EXPECT_LT(maxAbsDiff(target.getEuclideanPoint(), x), 1e-12);
    EXPECT_LT((solveTask(tool_point, target) * tool_offset - x).norm(), 1e-6);
}

TEST(PandaReachingTasks, PointOntoLine)
{
    const Eigen::Vector3d x = referencePoint(), u = Eigen::Vector3d::UnitY(), a = x - 0.2 * u;
    const Line<double> target(Point<double>(a), Point<double>(Eigen::Vector3d(x + 0.3 * u)));
    EXPECT_LT(maxAbsDiff(target.getDirection(), u), 1e-12);
    EXPECT_LT(distanceFromLine(target.getClosestPointToOrigin(), a, u), 1e-12);
    EXPECT_LT(distanceFromLine(solveTask(tool_point, target) * tool_offset, a, u), 1e-6);
}

TEST(PandaReachingTasks, PointOntoEitherPointOfAPair)
{
    const Eigen::Vector3d x = referencePoint(), y = placed(robot().getRandomConfiguration(std::uint64_t(8)), tool_offset);
    const PointPair<double> target{ Point<double>(x), Point<double>(y) };
    const auto [first, second] = target.getPoints();
    EXPECT_LT(maxAbsDiff(first.getEuclideanPoint(), x), 1e-9);
    EXPECT_LT(maxAbsDiff(second.getEuclideanPoint(), y), 1e-9);
    const Eigen::Vector3d p = solveTask(tool_point, target) * tool_offset;
    EXPECT_LT(std::min((p - x).norm(), (p - y).norm()), 1e-6);
}

TEST(PandaReachingTasks, PointOntoCircle)
{
    // A horizontal ring of 10 cm radius through x, centred 10 cm from it along -x.
    const double radius = 0.1;
    const Eigen::Vector3d x = referencePoint(), c = x - radius * Eigen::Vector3d::UnitX(), n = Eigen::Vector3d::UnitZ(), y = radius * Eigen::Vector3d::UnitY();
    const Circle<double> target(Point<double>(x), Point<double>(Eigen::Vector3d(c + y)), Point<double>(Eigen::Vector3d(c - y)));
    EXPECT_LT(maxAbsDiff(target.getCenter(), c), 1e-9);
    EXPECT_NEAR(target.getRadius(), radius, 1e-9);
    EXPECT_LT(std::min((target.getPlane().getNormal() - n).norm(), (target.getPlane().getNormal() + n).norm()), 1e-9);
    // The distance of p from the circle: sqrt(h^2 + (rho - r)^2) with its height h and in-plane distance rho.
    const Eigen::Vector3d p = solveTask(tool_point, target) * tool_offset;
    const double height = n.dot(p - c);
    EXPECT_LT(std::hypot(height, (p - c - height * n).norm() - radius), 1e-6);
}

TEST(PandaReachingTasks, PointOntoPlane)
{
    const Eigen::Vector3d x = referencePoint(), s(0.3, 0.0, 0.1), t(0.0, 0.3, -0.05), n = s.cross(t).normalized();
    const Plane<double> target(Point<double>(x), Point<double>(Eigen::Vector3d(x + s)), Point<double>(Eigen::Vector3d(x + t)));
    EXPECT_LT(maxAbsDiff(target.getNormal(), n), 1e-9);
    EXPECT_NEAR(target.getDistance(), n.dot(x), 1e-9);
    EXPECT_LT(std::abs(n.dot(solveTask(tool_point, target) * tool_offset - x)), 1e-6);
}

TEST(PandaReachingTasks, PointOntoSphere)
{
    const double radius = 0.15;
    const Eigen::Vector3d c = referencePoint() + radius * Eigen::Vector3d(1.0, -1.0, 1.0).normalized();
    const Sphere<double> target(Point<double>(c), radius);
    EXPECT_LT(maxAbsDiff(target.getCenter(), c), 1e-9);
    EXPECT_NEAR(target.getRadius(), radius, 1e-9);
    EXPECT_LT(std::abs((solveTask(tool_point, target) * tool_offset - c).norm() - radius), 1e-6);
}

TEST(PandaReachingTasks, GripperAxisThroughPoint)
{
    // The point 25 cm ahead of the TCP at the reference configuration.
    const Eigen::Vector3d x = placed(reference(), Eigen::Vector3d(0.0, 0.0, 0.25));
    const Point<double> target(x);
    EXPECT_LT(maxAbsDiff(gripper_axis.getDirection(), Eigen::Vector3d::UnitZ()), 1e-12);
    const Eigen::Isometry3d pose = solveTask(gripper_axis, target);
    EXPECT_LT(distanceFromLine(x, pose.translation(), pose.linear().col(2)), 1e-6);
}

TEST(PandaReachingTasks, GripperAxisOntoLine)
{
    // The gripper axis at the reference configuration, oriented alike.
    const Line<double> moved = robot().getEEMotor(reference()).apply(gripper_axis);
    const Eigen::Vector3d u = moved.getDirection(), a = moved.getClosestPointToOrigin();
    const Line<double> target(Point<double>(Eigen::Vector3d(a - 0.2 * u)), Point<double>(Eigen::Vector3d(a + 0.3 * u)));
    EXPECT_LT(maxAbsDiff(target.getDirection(), u), 1e-12);
    EXPECT_LT(distanceFromLine(target.getClosestPointToOrigin(), a, u), 1e-12);
    // The angle between the directions (oriented: opposite ones count as pi) and the distance of the target line
    // from the tool line (they are parallel at the solution: the distance of the target line from the TCP).
    const Eigen::Isometry3d pose = solveTask(gripper_axis, target);
    const Eigen::Vector3d d = pose.linear().col(2), p = pose.translation();
    EXPECT_LT(std::atan2(d.cross(u).norm(), d.dot(u)), 1e-6);
    EXPECT_LT(distanceFromLine(p, a, u), 1e-6);
}
