// Inverse-kinematics costs against finite differences and automatic differentiation, their zeros at
// incidence, and the bounded solver on reachable, singular, limit and unreachable targets.
#include <chrono>
#include <gafro/optimization.hpp>
#include <gtest/gtest.h>
#include <map>
#include <unsupported/Eigen/AutoDiff>

using namespace gafro;

namespace
{
    using Vector7 = Eigen::Matrix<double, 7, 1>;

    const FrankaEmikaRobot<double> &robot()
    {
        static const FrankaEmikaRobot<double> r;
        return r;
    }

    template <class Cost>
    void expectJacobianMatchesCentralDifferences(const Cost &cost, const Vector7 &q, double tolerance = 1e-7)
    {
        typename Cost::Residual r;
        typename Cost::Jacobian j;
        cost.getErrorAndJacobian(q, r, j);
        // The same residual up to rounding: the Jacobian's pass multiplies the joint motors from the end effector
        // to the base, forward kinematics from the base.
        ASSERT_LT((r - cost.getError(q)).cwiseAbs().maxCoeff(), 1e-14);
        const double h = 1e-6;
        for (int i = 0; i < 7; ++i)
        {
            Vector7 dq = Vector7::Zero();
            dq(i) = h;
            const typename Cost::Residual fd = (cost.getError(q + dq) - cost.getError(q - dq)) / (2 * h);
            ASSERT_LT((j.col(i) - fd).cwiseAbs().maxCoeff(), tolerance) << "column " << i << "\n" << j.col(i).transpose() << "\n" << fd.transpose();
        }
    }

    /// A tool and a target in incidence at the configuration qt, and a copy of the target moved off it.
    struct Scene
    {
        Point<double> tool_point{ 0.0, 0.0, 0.05 };
        Line<double> tool_line{ Point<double>(0.0, 0.0, 0.0), Point<double>(0.0, 0.0, 1.0) };
        Plane<double> tool_plane = Plane<double>::fromNormalAndDistance(Eigen::Vector3d::UnitZ(), 0.02);
    };
}  // namespace

TEST(InverseKinematicsCosts, MotorCostJacobianIsExactIncludingAtTheSolution)
{
    std::mt19937 rng(1);
    for (int k = 0; k < 50; ++k)
    {
        const Vector7 qt = robot().getRandomConfiguration(rng);
        const Vector7 q = k == 0 ? qt : robot().getRandomConfiguration(rng);
        const SingleManipulatorMotorCost<double, 7> cost(robot(), robot().getEEMotor(qt));
        expectJacobianMatchesCentralDifferences(cost, q);
        if (k == 0)
        {
            EXPECT_LT(cost.getError(q).norm(), 1e-12);
            // At the solution the Gauss-Newton Hessian is J^T J with J the body Jacobian: rank 6.
            const Eigen::Matrix<double, 7, 7> h = cost.getHessian(q);
            const Eigen::FullPivLU<Eigen::Matrix<double, 7, 7>> lu(h);
            EXPECT_EQ(lu.rank(), 6);
        }
        EXPECT_NEAR(cost.getValue(q), 0.5 * cost.getError(q).squaredNorm(), 1e-15);
        EXPECT_LT((cost.getGradient(q) - cost.getJacobian(q).transpose() * cost.getError(q)).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(InverseKinematicsCosts, MotorCostJacobianAgreesWithAutomaticDifferentiation)
{
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 7, 1>>;
    const FrankaEmikaRobot<AD> ad_robot;
    std::mt19937 rng(2);
    for (int k = 0; k < 5; ++k)
    {
        const Vector7 qt = robot().getRandomConfiguration(rng), q = robot().getRandomConfiguration(rng);
        const Motor<double> target = robot().getEEMotor(qt);
        Motor<AD> ad_target;
        for (int c = 0; c < 8; ++c)
        {
            ad_target.vector()(c) = AD(target.vector()(c));
        }
        Eigen::Matrix<AD, 7, 1> qa;
        for (int i = 0; i < 7; ++i)
        {
            qa(i) = AD(q(i), 7, i);
        }
        const auto r = SingleManipulatorMotorCost<AD, 7>(ad_robot, ad_target).getError(qa);
        Eigen::Matrix<double, 6, 7> j;
        for (int row = 0; row < 6; ++row)
        {
            j.row(row) = r(row).derivatives().transpose();
        }
        EXPECT_LT((j - SingleManipulatorMotorCost<double, 7>(robot(), target).getJacobian(q)).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(InverseKinematicsCosts, EveryPrimitivePairIsZeroAtIncidenceAndHasAnExactJacobian)
{
    std::mt19937 rng(3);
    const Scene s;
    for (int k = 0; k < 20; ++k)
    {
        const Vector7 qt = robot().getRandomConfiguration(rng), q = robot().getRandomConfiguration(rng);
        const Motor<double> m = robot().getEEMotor(qt);
        const Point<double> p = m.apply(s.tool_point);
        const Line<double> l = m.apply(s.tool_line);
        const Plane<double> e = m.apply(s.tool_plane);
        const Eigen::Vector3d x = p.getEuclideanPoint(), d = l.getDirection();
        const Eigen::Vector3d u = d.unitOrthogonal(), w = d.cross(u);
        // Targets through the moved tool.
        const Line<double> line_through_p(p, Point<double>(Eigen::Vector3d(x + u)));
        const PointPair<double> pair(p, Point<double>(Eigen::Vector3d(x + 0.3 * u)));
        const Circle<double> circle(p, Point<double>(Eigen::Vector3d(x + 0.4 * u + 0.2 * w)), Point<double>(Eigen::Vector3d(x + 0.1 * u - 0.3 * w)));
        const Plane<double> plane_through_p(p, Point<double>(Eigen::Vector3d(x + u)), Point<double>(Eigen::Vector3d(x + w)));
        const Sphere<double> sphere(Point<double>(Eigen::Vector3d(x + 0.25 * u)), 0.25);
        const Point<double> on_line(Eigen::Vector3d(l.getClosestPointToOrigin() + 0.7 * d));
        const Plane<double> plane_with_line(Point<double>(Eigen::Vector3d(x)), Point<double>(Eigen::Vector3d(x + d)), Point<double>(Eigen::Vector3d(x + u)));

        const auto check = [&](const auto &cost, const char *name) {
            EXPECT_LT(cost.getError(qt).norm(), 1e-9) << name << ": not zero at incidence";
            EXPECT_GT(cost.getError(q).norm(), 1e-6) << name << ": zero off incidence";
            expectJacobianMatchesCentralDifferences(cost, q, 1e-6);
        };
        check(SingleManipulatorTarget<double, 7, Point<double>, Point<double>>(robot(), s.tool_point, p), "point-point");
        check(SingleManipulatorTarget<double, 7, Point<double>, Line<double>>(robot(), s.tool_point, line_through_p), "point-line");
        check(SingleManipulatorTarget<double, 7, Point<double>, PointPair<double>>(robot(), s.tool_point, pair), "point-pointpair");
        check(SingleManipulatorTarget<double, 7, Point<double>, Circle<double>>(robot(), s.tool_point, circle), "point-circle");
        check(SingleManipulatorTarget<double, 7, Point<double>, Plane<double>>(robot(), s.tool_point, plane_through_p), "point-plane");
        check(SingleManipulatorTarget<double, 7, Point<double>, Sphere<double>>(robot(), s.tool_point, sphere), "point-sphere");
        check(SingleManipulatorTarget<double, 7, Line<double>, Point<double>>(robot(), s.tool_line, on_line), "line-point");
        check(SingleManipulatorTarget<double, 7, Line<double>, Line<double>>(robot(), s.tool_line, l), "line-line");
        check(SingleManipulatorTarget<double, 7, Plane<double>, Plane<double>>(robot(), s.tool_plane, e), "plane-plane");
        check(SingleManipulatorTarget<double, 7, Line<double>, Plane<double>>(robot(), s.tool_line, plane_with_line), "line-plane");
        // The residuals are distances: the point-plane residual of a point moved 0.1 along the normal is 0.1.
        const Plane<double> shifted = Plane<double>::fromNormalAndDistance(plane_through_p.getNormal(), plane_through_p.getDistance() - 0.1);
        EXPECT_NEAR((SingleManipulatorTarget<double, 7, Point<double>, Plane<double>>(robot(), s.tool_point, shifted).getError(qt)(0)), 0.1, 1e-12);
    }
}

TEST(InverseKinematicsSolver, TheCallWithoutOptionsSolvesReachablePosesWithinTheLimits)
{
    // The defaults are the product: at least 99.9 % of random reachable poses from random starts, every
    // answer finite and within the limits, every converged one at the target (checked on the 4x4 matrices).
    std::mt19937 rng(4);
    int converged = 0;
    const int trials = 2000;
    for (int k = 0; k < trials; ++k)
    {
        const Vector7 qt = robot().getRandomConfiguration(rng), q0 = robot().getRandomConfiguration(rng);
        const Motor<double> target = robot().getEEMotor(qt);
        const auto result = solveInverseKinematics(robot(), target, q0);
        ASSERT_TRUE(result.q.allFinite());
        ASSERT_TRUE((result.q.array() >= robot().getJointLimitsMin().array()).all());
        ASSERT_TRUE((result.q.array() <= robot().getJointLimitsMax().array()).all());
        if (result.converged())
        {
            ++converged;
            const Eigen::Matrix4d error = robot().getEEMotor(result.q).toTransformationMatrix() - target.toTransformationMatrix();
            ASSERT_LT(error.cwiseAbs().maxCoeff(), 1e-8);
        }
    }
    EXPECT_GE(converged, trials - trials / 1000);
}

TEST(InverseKinematicsSolver, TheCallWithoutOptionsSolvesEveryPrimitivePair)
{
    std::mt19937 rng(6);
    const Scene s;
    const int trials = 200;
    std::map<std::string, int> converged;
    for (int k = 0; k < trials; ++k)
    {
        const Vector7 qt = robot().getRandomConfiguration(rng), q0 = robot().getRandomConfiguration(rng);
        const Motor<double> m = robot().getEEMotor(qt);
        const Point<double> p = m.apply(s.tool_point);
        const Line<double> l = m.apply(s.tool_line);
        const Eigen::Vector3d x = p.getEuclideanPoint(), d = l.getDirection();
        const Eigen::Vector3d u = d.unitOrthogonal(), w = d.cross(u);
        const auto at = [](const Eigen::Vector3d &v) { return Point<double>(Eigen::Vector3d(v)); };
        const auto solve = [&](const auto &cost, const std::string &name) {
            const auto result = solveInverseKinematics(robot(), cost, q0);
            ASSERT_TRUE(result.q.allFinite()) << name;
            ASSERT_TRUE((result.q.array() >= robot().getJointLimitsMin().array()).all()) << name;
            ASSERT_TRUE((result.q.array() <= robot().getJointLimitsMax().array()).all()) << name;
            converged[name] += result.converged() && cost.getError(result.q).norm() <= 1e-9 ? 1 : 0;
        };
        solve(SingleManipulatorTarget<double, 7, Point<double>, Point<double>>(robot(), s.tool_point, p), "point-point");
        solve(SingleManipulatorTarget<double, 7, Point<double>, Line<double>>(robot(), s.tool_point, Line<double>(p, at(x + u))), "point-line");
        solve(SingleManipulatorTarget<double, 7, Point<double>, Circle<double>>(robot(), s.tool_point, Circle<double>(p, at(x + 0.2 * u), at(x + 0.1 * w))),
              "point-circle");
        solve(SingleManipulatorTarget<double, 7, Point<double>, Sphere<double>>(robot(), s.tool_point, Sphere<double>(at(x + 0.2 * u), 0.2)), "point-sphere");
        solve(SingleManipulatorTarget<double, 7, Line<double>, Line<double>>(robot(), s.tool_line, l), "line-line");
        solve(SingleManipulatorTarget<double, 7, Plane<double>, Plane<double>>(robot(), s.tool_plane, m.apply(s.tool_plane)), "plane-plane");
    }
    for (const auto &[name, count] : converged)
    {
        EXPECT_GE(count, trials - 1) << name;
    }
}

TEST(InverseKinematicsSolver, SingularConfigurationsAndTargetsAtTheLimits)
{
    const InverseKinematicsOptions<double> options;  // the defaults
    // The arm stretched upright (joints 2, 4, 6 at the straight configuration within their limits) and a
    // target there: the Jacobian loses rank at the solution.
    Vector7 straight;
    straight << 0.0, 0.0, 0.0, -0.4, 0.0, 0.0, 0.0;  // joint 4 at its upper limit, joint 6 at zero
    const Vector7 start = Vector7::Constant(0.1).cwiseMin(robot().getJointLimitsMax());
    const auto near_singular = solveInverseKinematics(robot(), robot().getEEMotor(straight), start, options);
    EXPECT_TRUE(near_singular.converged()) << toString(near_singular.status) << " residual " << near_singular.residual;
    // Targets whose solution has joints at their limits.
    std::mt19937 rng(5);
    for (int k = 0; k < 20; ++k)
    {
        Vector7 qt = robot().getRandomConfiguration(rng);
        qt(k % 7) = (k % 2 == 0) ? robot().getJointLimitsMin()(k % 7) : robot().getJointLimitsMax()(k % 7);
        const auto result = solveInverseKinematics(robot(), robot().getEEMotor(qt), robot().getRandomConfiguration(rng), options);
        EXPECT_TRUE(result.converged()) << "joint " << k % 7 << ": " << toString(result.status) << " residual " << result.residual;
    }
}

TEST(InverseKinematicsSolver, UnreachableTargetsAndInvalidInputEndWithAStatus)
{
    // The Panda reaches about 0.86 m from its shoulder: 3 m away is out of reach from every start, and each
    // start ends when the cost stops decreasing, well before the iteration limit.
    const Motor<double> far(Translator<double>(Eigen::Vector3d(3.0, 0.0, 0.5)));
    const auto result = solveInverseKinematics(robot(), far, Vector7(robot().getRandomConfiguration(std::uint64_t(1))));
    EXPECT_EQ(result.status, InverseKinematicsStatus::stalled);
    EXPECT_GT(result.residual, 1.0);
    EXPECT_LT(result.iterations, (InverseKinematicsOptions<double>().restarts + 1) * InverseKinematicsOptions<double>().max_iterations / 2);
    EXPECT_TRUE(result.q.allFinite());

    // A reachable target with too few iterations ends at the limit, with a residual that says so.
    InverseKinematicsOptions<double> one;
    one.max_iterations = 1;
    one.restarts = 0;
    const Motor<double> reachable = robot().getEEMotor(robot().getRandomConfiguration(std::uint64_t(2)));
    const auto limited = solveInverseKinematics(robot(), reachable, Vector7(robot().getRandomConfiguration(std::uint64_t(3))), one);
    EXPECT_EQ(limited.status, InverseKinematicsStatus::iteration_limit);
    EXPECT_GT(limited.residual, one.tolerance);

    Vector7 nan = Vector7::Zero();
    nan(2) = std::nan("");
    EXPECT_EQ(solveInverseKinematics(robot(), far, nan).status, InverseKinematicsStatus::invalid_input);
    EXPECT_TRUE(solveInverseKinematics(robot(), far, nan).q.allFinite());
    Vector7 outside = Vector7::Zero();
    outside(3) = 1.0;  // joint 4 must stay below -0.4
    const auto rejected = solveInverseKinematics(robot(), far, outside);
    EXPECT_EQ(rejected.status, InverseKinematicsStatus::invalid_input);
    EXPECT_EQ(rejected.residual, std::numeric_limits<double>::infinity()) << "invalid input must not read as a zero residual";
}

TEST(InverseKinematicsSolver, TargetsJustOutOfReachEndStalledWithinTheBudget)
{
    // Poses a little beyond the Panda's reach (0.95 to 1.3 m from the shoulder at z = 0.333 m), any orientation:
    // every one ends stalled (none runs to the iteration limit), well within (restarts + 1) * max_iterations.
    const InverseKinematicsOptions<double> defaults;
    std::mt19937_64 generator(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), distance(0.95, 1.3);
    int worst = 0;
    double worst_ms = 0;
    for (int k = 0; k < 20; ++k)
    {
        Eigen::Vector3d direction(unit(generator), unit(generator), std::abs(unit(generator)));
        direction.normalize();
        const Eigen::Vector3d position = Eigen::Vector3d(0, 0, 0.333) + distance(generator) * direction;
        const Eigen::Quaterniond orientation = Eigen::Quaterniond(unit(generator), unit(generator), unit(generator), unit(generator)).normalized();
        const Motor<double> target{ Translator<double>(position), Rotor<double>(orientation) };
        const auto started = std::chrono::steady_clock::now();
        const auto result = solveInverseKinematics(robot(), target, Vector7(robot().getRandomConfiguration(std::uint64_t(k))));
        worst_ms = std::max(worst_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
        EXPECT_EQ(result.status, InverseKinematicsStatus::stalled) << "target " << position.transpose() << ": " << toString(result.status);
        EXPECT_GT(result.residual, 1e-3);
        worst = std::max(worst, result.iterations);
    }
    std::printf("[ MEASURED ] unreachable poses: at most %d iterations, %.2f ms (this build)\n", worst, worst_ms);
    EXPECT_LT(worst, (defaults.restarts + 1) * defaults.max_iterations / 2) << "the worst unreachable target took " << worst << " iterations";
}

TEST(InverseKinematicsSolver, AJointLimitMarginKeepsEveryJointInside)
{
    InverseKinematicsOptions<double> options;
    options.joint_limit_margin = 0.1;
    const Vector7 lower = (robot().getJointLimitsMin().array() + 0.1).matrix();
    const Vector7 upper = (robot().getJointLimitsMax().array() - 0.1).matrix();
    std::mt19937_64 generator(11);
    int converged = 0;
    for (int k = 0; k < 50; ++k)
    {
        // A pose reachable inside the margins, from a start at a limit (clamped into the margins by the solver).
        Vector7 q = robot().getRandomConfiguration(generator);
        q = q.cwiseMax(lower).cwiseMin(upper);
        const Vector7 start = k % 2 == 0 ? Vector7(robot().getJointLimitsMin()) : Vector7(robot().getJointLimitsMax());
        const auto result = solveInverseKinematics(robot(), robot().getEEMotor(q), start, options);
        converged += result.converged();
        EXPECT_TRUE(((result.q - lower).array() >= -1e-12).all() && ((upper - result.q).array() >= -1e-12).all())
          << "pose " << k << ": " << result.q.transpose();
    }
    EXPECT_GE(converged, 49);
    // A negative margin is an error, not a wider box.
    options.joint_limit_margin = -0.1;
    EXPECT_THROW((void)solveInverseKinematics(robot(), robot().getEEMotor(Vector7::Zero()), Vector7(robot().getJointLimitsMin()), options),
                 std::invalid_argument);
}

TEST(InverseKinematicsSolver, TargetsThatAreNotMotionsAreInvalidInput)
{
    const Vector7 q0 = robot().getRandomConfiguration(std::uint64_t(4));
    const Motor<double> target = robot().getEEMotor(robot().getRandomConfiguration(std::uint64_t(5)));
    Eigen::Matrix<double, 8, 1> broken = target.vector();
    broken(7) += 0.5;  // the e123i part of M ~M is now 1: no rigid motion has it
    const auto result = solveInverseKinematics(robot(), Motor<double>(broken), q0);
    EXPECT_EQ(result.status, InverseKinematicsStatus::invalid_input);
    EXPECT_EQ(result.residual, std::numeric_limits<double>::infinity());
    EXPECT_EQ(result.iterations, 0);
    EXPECT_EQ(solveInverseKinematics(robot(), Motor<double>(Motor<double>::Base()), q0).status, InverseKinematicsStatus::invalid_input);
    Eigen::Matrix<double, 8, 1> nan = target.vector();
    nan(4) = std::nan("");
    EXPECT_EQ(solveInverseKinematics(robot(), Motor<double>(nan), q0).status, InverseKinematicsStatus::invalid_input);
    // A positive multiple of a motor is the same motion: solved like the unit motor.
    const auto scaled = solveInverseKinematics(robot(), Motor<double>(Eigen::Matrix<double, 8, 1>(3.0 * target.vector())), q0);
    ASSERT_TRUE(scaled.converged()) << toString(scaled.status);
    EXPECT_LT((robot().getEEMotor(scaled.q).toTransformationMatrix() - target.toTransformationMatrix()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(InverseKinematicsSolver, PrimitiveTargetsAndWeightedCosts)
{
    std::mt19937 rng(6);
    const Scene s;
    InverseKinematicsOptions<double> options;
    options.restarts = 5;
    for (int k = 0; k < 20; ++k)
    {
        const Vector7 qt = robot().getRandomConfiguration(rng);
        const Motor<double> m = robot().getEEMotor(qt);
        const Point<double> goal = m.apply(s.tool_point);
        const Sphere<double> sphere(goal, 0.1);
        const auto point = solveInverseKinematics(robot(), SingleManipulatorTarget<double, 7, Point<double>, Point<double>>(robot(), s.tool_point, goal),
                                                  robot().getRandomConfiguration(rng), options);
        EXPECT_TRUE(point.converged());
        EXPECT_LT((robot().getEEMotor(point.q).apply(s.tool_point).getEuclideanPoint() - goal.getEuclideanPoint()).norm(), 1e-9);
        // A point on a sphere, plus a posture term: the posture pulls, the sphere residual still vanishes at the
        // optimum only approximately, so check the weighted optimum is on the sphere to the weight's order.
        const WeightedCostSum cost(SingleManipulatorTarget<double, 7, Point<double>, Sphere<double>>(robot(), s.tool_point, sphere), 1.0,
                                   JointPostureCost<double, 7>(robot(), qt), 1e-8);
        InverseKinematicsOptions<double> loose = options;
        loose.tolerance = 1e-3;
        const auto combined = solveInverseKinematics(robot(), cost, robot().getRandomConfiguration(rng), loose);
        EXPECT_NE(combined.status, InverseKinematicsStatus::invalid_input);
        EXPECT_LT(std::abs((robot().getEEMotor(combined.q).apply(s.tool_point).getEuclideanPoint() - goal.getEuclideanPoint()).norm() - 0.1), 1e-3)
          << toString(combined.status) << " " << combined.residual << " " << combined.iterations;
    }
}
