// The Franka Emika Panda against references computed differently (the tutorials franka_emika_kinematics_and_dynamics
// and franka_emika_geometric_primitives): its pose against the published Denavit-Hartenberg parameters, Jacobians
// against central differences, the dynamics against the energies of the links, the Lagrange form of the Coriolis
// torques, Eigen's solve of M ddq = tau - ID(q, dq, 0) and virtual work; and primitives fixed to the tool moved
// by the end-effector motor against the primitives through the points moved by the same isometry.
#include "panda_dh_reference.hpp"

#include <gafro/optimization.hpp>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

using namespace gafro;
using gafro_test::pandaDhPose;

namespace
{
    using Robot = FrankaEmikaRobot<double>;
    using Vector7 = Robot::Vector;
    using Matrix7 = Robot::Matrix;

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

    template <class A, class B>
    double coefficientDifference(const A &a, const B &b)
    {
        return (a - b).evaluate().maxAbsCoefficient();
    }

    Vector7 ready()
    {
        constexpr double pi = std::numbers::pi;
        return (Vector7() << 0.0, -0.25 * pi, 0.0, -0.75 * pi, 0.0, 0.5 * pi, 0.25 * pi).finished();
    }

    /// The angular velocity w with R(t + dt) R(t - dt)^T = exp(2 dt [w]x).
    Eigen::Vector3d angularVelocity(const Eigen::Matrix3d &plus, const Eigen::Matrix3d &minus, double dt)
    {
        const Eigen::AngleAxisd rotation(Eigen::Matrix3d(plus * minus.transpose()));
        return rotation.angle() * rotation.axis() / (2.0 * dt);
    }

    /// Central differences of the end-effector pose along each joint: the world-aligned Jacobian as (v; w).
    Eigen::Matrix<double, 6, 7> worldAlignedByDifferences(const Vector7 &q, double h)
    {
        Eigen::Matrix<double, 6, 7> j;
        for (int i = 0; i < 7; ++i)
        {
            const Eigen::Isometry3d plus = robot().getEEMotor(q + h * Vector7::Unit(i)).toIsometry();
            const Eigen::Isometry3d minus = robot().getEEMotor(q - h * Vector7::Unit(i)).toIsometry();
            j.col(i) << (plus.translation() - minus.translation()) / (2.0 * h), angularVelocity(plus.linear(), minus.linear(), h);
        }
        return j;
    }

    /// The kinetic energy of the links moving with dq at q, sum 0.5 (m |v_c|^2 + w^T I w), with the link
    /// velocities from central differences of their poses.
    double kineticEnergy(const Vector7 &q, const Vector7 &dq, double dt)
    {
        double energy = 0.0;
        const System<double>::Vector at = q, plus_q = q + dt * dq, minus_q = q - dt * dq;
        for (const Link<double> &link : robot().getLinks())
        {
            const Inertia<double> &inertia = link.getInertia();
            if (inertia.mass() <= 0.0)
            {
                continue;
            }
            const Eigen::Isometry3d pose = robot().computeLinkMotor(link.getName(), at).toIsometry();
            const Eigen::Isometry3d plus = robot().computeLinkMotor(link.getName(), plus_q).toIsometry();
            const Eigen::Isometry3d minus = robot().computeLinkMotor(link.getName(), minus_q).toIsometry();
            const Eigen::Vector3d v = (plus * inertia.centerOfMass() - minus * inertia.centerOfMass()) / (2.0 * dt);
            const Eigen::Vector3d w = angularVelocity(plus.linear(), minus.linear(), dt);
            const Eigen::Matrix3d tensor = pose.linear() * inertia.tensorAboutCenterOfMass() * pose.linear().transpose();
            energy += 0.5 * inertia.mass() * v.squaredNorm() + 0.5 * w.dot(tensor * w);
        }
        return energy;
    }

    /// The potential energy -sum m g . c of the links.
    double potentialEnergy(const Vector7 &q, const Eigen::Vector3d &gravity)
    {
        double energy = 0.0;
        for (const Link<double> &link : robot().getLinks())
        {
            const Inertia<double> &inertia = link.getInertia();
            energy -= inertia.mass() * gravity.dot(robot().computeLinkMotor(link.getName(), System<double>::Vector(q)).toIsometry() * inertia.centerOfMass());
        }
        return energy;
    }

    /// The Coriolis and centrifugal torques from the mass matrix alone (Lagrange): Mdot dq - 0.5 d(dq^T M dq)/dq,
    /// both derivatives by central differences.
    Vector7 christoffelTorques(const Vector7 &q, const Vector7 &dq, double h)
    {
        const auto mass = [](const Vector7 &at) { return robot().getMassMatrix(at); };
        const Matrix7 m_dot = (mass(q + h * dq) - mass(q - h * dq)) / (2.0 * h);
        Vector7 gradient;
        for (int i = 0; i < 7; ++i)
        {
            const Vector7 e = h * Vector7::Unit(i);
            gradient(i) = (dq.dot(mass(q + e) * dq) - dq.dot(mass(q - e) * dq)) / (2.0 * h);
        }
        return m_dot * dq - 0.5 * gradient;
    }

    double scaleOf(const Vector7 &v)
    {
        return std::max(1.0, v.cwiseAbs().maxCoeff());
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

TEST(PandaReferences, KinematicsAgainstDenavitHartenbergAndFiniteDifferences)
{
    for (const Vector7 &q : { ready(), robot().getRandomConfiguration(std::uint64_t(5)), robot().getRandomConfiguration(std::uint64_t(11)) })
    {
        const Motor<double> ee = robot().getEEMotor(q);
        EXPECT_LT(maxAbsDiff(ee.toTransformationMatrix(), pandaDhPose(q).matrix()), 1e-6) << q.transpose();
        const double h = 1e-6;
        EXPECT_LT(maxAbsDiff(ScrewLayout<double>::toLinearAngular(robot().getJacobian(q, ReferenceFrame::local_world_aligned)), worldAlignedByDifferences(q, h)),
                  1e-6);
        // Spatial twists log(M(q + h e_i) ~M(q)) / h, body twists log(~M(q) M(q + h e_i)) / h, motor coefficients.
        Robot::GeometricJacobian spatial, body;
        Robot::AnalyticJacobian analytic;
        const Motor<double> reverse = ee.reverse();
        for (int i = 0; i < 7; ++i)
        {
            const Motor<double> plus = robot().getEEMotor(q + h * Vector7::Unit(i)), minus = robot().getEEMotor(q - h * Vector7::Unit(i));
            const Motor<double> spatial_plus = plus * reverse, spatial_minus = minus * reverse, body_plus = reverse * plus, body_minus = reverse * minus;
            spatial.col(i) = (spatial_plus.log().vector() - spatial_minus.log().vector()) / (2.0 * h);
            body.col(i) = (body_plus.log().vector() - body_minus.log().vector()) / (2.0 * h);
            analytic.col(i) = (plus.vector() - minus.vector()) / (2.0 * h);
        }
        EXPECT_LT(maxAbsDiff(robot().getEEGeometricJacobian(q), spatial), 1e-6);
        EXPECT_LT(maxAbsDiff(robot().getEEFrameJacobian(q), body), 1e-6);
        EXPECT_LT(maxAbsDiff(robot().getEEAnalyticJacobian(q), analytic), 1e-6);
    }
}

TEST(PandaReferences, DynamicsAgainstEnergiesLagrangeAndEigen)
{
    const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
    const Vector7 zero = Vector7::Zero();
    const Vector7 dq = (Vector7() << 0.3, -0.5, 0.4, 0.6, -0.7, 0.2, 0.9).finished();
    const Vector7 ddq = (Vector7() << 1.0, -0.8, 0.5, 1.2, -1.5, 0.7, -0.4).finished();
    const Vector7 tau_other = (Vector7() << 5.0, -20.0, 3.0, 10.0, -1.0, 2.0, 0.5).finished();
    for (const Vector7 &q : { ready(), robot().getRandomConfiguration(std::uint64_t(5)), robot().getRandomConfiguration(std::uint64_t(11)) })
    {
        // M(q): symmetric, positive definite, and 0.5 dq^T M dq is the kinetic energy of the links.
        const Matrix7 M = robot().getMassMatrix(q);
        EXPECT_LT(maxAbsDiff(M, Matrix7(M.transpose())), 1e-12);
        const Eigen::LLT<Matrix7> llt(M);
        EXPECT_EQ(llt.info(), Eigen::Success);
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix7>(M).eigenvalues().minCoeff(), 0.0);
        EXPECT_NEAR(0.5 * dq.dot(M * dq), kineticEnergy(q, dq, 1e-6), 1e-6);

        // g(q) = ID(q, 0, 0) is the gradient of the potential energy; without gravity it is zero.
        const Vector7 g = robot().computeJointTorques(q, zero, zero, gravity);
        Vector7 gradient;
        for (int i = 0; i < 7; ++i)
        {
            gradient(i) = (potentialEnergy(q + 1e-5 * Vector7::Unit(i), gravity) - potentialEnergy(q - 1e-5 * Vector7::Unit(i), gravity)) / 2e-5;
        }
        EXPECT_LT(maxAbsDiff(g, gradient), 1e-6);
        EXPECT_LT(robot().computeJointTorques(q, zero, zero, Eigen::Vector3d::Zero()).cwiseAbs().maxCoeff(), 1e-12);

        // tau = M ddq + c + g: the bias ID(q, dq, 0) less g is the Lagrange form of the Coriolis torques.
        const Vector7 tau = robot().computeJointTorques(q, dq, ddq, gravity);
        const Vector7 bias = robot().computeJointTorques(q, dq, zero, gravity);
        EXPECT_LT(maxAbsDiff(Vector7(M * ddq + bias), tau) / scaleOf(tau), 1e-9);
        EXPECT_LT(maxAbsDiff(Vector7(bias - g), christoffelTorques(q, dq, 1e-5)), 1e-6);
        // Forward dynamics: FD(ID(ddq)) = ddq, and for any torque Eigen's solve of M ddq = tau - ID(q, dq, 0).
        EXPECT_LT(maxAbsDiff(robot().computeJointAccelerations(q, dq, tau, gravity), ddq), 1e-8);
        const Vector7 solve = llt.solve(tau_other - bias);
        EXPECT_LT(maxAbsDiff(robot().computeJointAccelerations(q, dq, tau_other, gravity), solve) / scaleOf(solve), 1e-9);

        // A wrench on the TCP (force and torque in its frame) costs -J^T F by virtual work, with J (v; w) from
        // central differences and F in base axes; the holding torques keep the arm still; ABA with the wrench.
        const Eigen::Vector3d force(5.0, -3.0, -20.0), torque(0.5, 1.0, -0.3);
        const Wrench<double> wrench(torque, force);
        const Eigen::Matrix3d rotation = robot().getEEMotor(q).getRotor().toRotationMatrix();
        const Eigen::Matrix<double, 6, 1> wrench_in_base = (Eigen::Matrix<double, 6, 1>() << rotation * force, rotation * torque).finished();
        const Vector7 holding = robot().computeJointTorques(q, zero, zero, gravity, &wrench);
        EXPECT_LT(maxAbsDiff(Vector7(holding - g), Vector7(-worldAlignedByDifferences(q, 1e-6).transpose() * wrench_in_base)), 1e-6);
        EXPECT_LT(robot().computeJointAccelerations(q, zero, holding, gravity, &wrench).cwiseAbs().maxCoeff(), 1e-9);
        const Vector7 solve_wrench = llt.solve(tau_other - robot().computeJointTorques(q, dq, zero, gravity, &wrench));
        EXPECT_LT(maxAbsDiff(robot().computeJointAccelerations(q, dq, tau_other, gravity, &wrench), solve_wrench) / scaleOf(solve_wrench), 1e-9);
    }
}

TEST(PandaReferences, PrimitivesFixedToTheToolMoveWithTheEndEffector)
{
    // In the TCP frame: a marker on the hand, the approach axis (tool z), the plane between the fingers (tool y-z),
    // a ball of 4 cm radius 3 cm ahead, the 3 cm rim of a cup 6 cm ahead.
    const Eigen::Vector3d marker(0.02, 0.0, -0.05), axis_end(0.0, 0.0, 0.1), plane_y(0.0, 0.1, 0.0), plane_z(0.0, 0.0, 0.1), ball_centre(0.0, 0.0, 0.03);
    const Eigen::Vector3d rim_1(0.03, 0.0, 0.06), rim_2(0.0, 0.03, 0.06), rim_3(-0.03, 0.0, 0.06);
    const Point<double> tcp;
    const Line<double> approach(tcp, Point<double>(axis_end));
    const Plane<double> finger_plane(tcp, Point<double>(plane_y), Point<double>(plane_z));
    const Sphere<double> ball(Point<double>(ball_centre), 0.04);
    const Circle<double> rim{ Point<double>(rim_1), Point<double>(rim_2), Point<double>(rim_3) };
    EXPECT_NEAR(rim.getRadius(), 0.03, 1e-12);
    const Eigen::Vector3d obstacle_centre(0.55, 0.25, 0.2);
    const Sphere<double> obstacle(Point<double>(obstacle_centre), 0.1);

    const Vector7 reaching = (Vector7() << 0.6, 0.3, -0.2, -1.8, 0.4, 2.2, -0.5).finished();
    for (const Vector7 &q : { ready(), reaching, robot().getRandomConfiguration(std::uint64_t(3)) })
    {
        const Motor<double> M = robot().getEEMotor(q);
        const Eigen::Isometry3d iso = M.toIsometry();
        const Eigen::Matrix3d R = iso.linear();
        const Eigen::Vector3d p = iso.translation();
        const auto moved = [&](const Eigen::Vector3d &x) { return Point<double>(Eigen::Vector3d(iso * x)); };
        EXPECT_LT(maxAbsDiff(iso.matrix(), pandaDhPose(q).matrix()), 1e-6);

        EXPECT_LT(maxAbsDiff(M.apply(tcp).getEuclideanPoint(), p), 1e-9);
        EXPECT_LT(maxAbsDiff(M.apply(Point<double>(marker)).getEuclideanPoint(), Eigen::Vector3d(iso * marker)), 1e-9);
        EXPECT_LT(coefficientDifference(M.apply(Point<double>(marker)), moved(marker)), 1e-9);

        const Line<double> line = M.apply(approach);
        EXPECT_LT(coefficientDifference(line, Line<double>(moved(Eigen::Vector3d::Zero()), moved(axis_end))), 1e-9);
        EXPECT_LT(maxAbsDiff(line.getDirection(), Eigen::Vector3d(R.col(2))), 1e-9);
        EXPECT_LT(maxAbsDiff(line.getMoment(), Eigen::Vector3d(p.cross(R.col(2)))), 1e-9);
        const Eigen::Vector3d d = line.getDirection();
        if (d.z() < -1e-3)  // the axis points down: where it meets the table z = 0 lies on it
        {
            EXPECT_LT((Point<double>(Eigen::Vector3d(p - p.z() / d.z() * d)) ^ line).evaluate().maxAbsCoefficient(), 1e-9);
        }

        const Plane<double> plane = M.apply(finger_plane);
        EXPECT_LT(coefficientDifference(plane, Plane<double>(moved(Eigen::Vector3d::Zero()), moved(plane_y), moved(plane_z))), 1e-9);
        EXPECT_LT(maxAbsDiff(plane.getNormal(), Eigen::Vector3d(R.col(0))), 1e-9);
        EXPECT_NEAR(plane.getDistance(), R.col(0).dot(p), 1e-9);

        const Sphere<double> ball_moved = M.apply(ball);
        const Eigen::Vector3d centre = iso * ball_centre;
        EXPECT_LT(maxAbsDiff(ball_moved.getCenter(), centre), 1e-9);
        EXPECT_NEAR(ball_moved.getRadius(), 0.04, 1e-9);
        EXPECT_LT(coefficientDifference(ball_moved, Sphere<double>(Point<double>(centre), 0.04)), 1e-9);
        // -S1* . S2* = 0.5 (|c1 - c2|^2 - r1^2 - r2^2) for dual spheres of unit weight.
        const Point<double> d1 = ball_moved.getDual(), d2 = obstacle.getDual();
        EXPECT_NEAR(-(d1 | d2).evaluate().get<blades::scalar>() / (d1.weight() * d2.weight()),
                    0.5 * ((centre - obstacle_centre).squaredNorm() - 0.04 * 0.04 - 0.1 * 0.1), 1e-9);

        const Circle<double> rim_moved = M.apply(rim);
        const Eigen::Vector3d rim_centre = iso * Eigen::Vector3d(0.0, 0.0, 0.06);
        EXPECT_LT(coefficientDifference(rim_moved, Circle<double>(moved(rim_1), moved(rim_2), moved(rim_3))), 1e-9);
        EXPECT_LT(maxAbsDiff(rim_moved.getCenter(), rim_centre), 1e-9);
        EXPECT_NEAR(rim_moved.getRadius(), 0.03, 1e-9);
        EXPECT_LT(maxAbsDiff(rim_moved.getPlane().getNormal(), Eigen::Vector3d(R.col(2))), 1e-9);
        EXPECT_NEAR(rim_moved.getPlane().getDistance(), R.col(2).dot(rim_centre), 1e-9);

        // The inverse motion brings them back.
        EXPECT_LT(coefficientDifference(M.inverse().apply(rim_moved), rim), 1e-9);
        EXPECT_LT(coefficientDifference(M.inverse().apply(line), approach), 1e-9);

        // A point of the left finger, which is the hand moved by 0.0584 m along z (the TCP: 0.1034 m).
        const Motor<double> finger = robot().computeLinkMotor("panda_leftfinger", System<double>::Vector(q));
        const Eigen::Vector3d fingertip(0.0, 0.01, 0.045);
        const Eigen::Vector3d fingertip_moved = finger.apply(Point<double>(fingertip)).getEuclideanPoint();
        EXPECT_LT(maxAbsDiff(fingertip_moved, Eigen::Vector3d(finger.toIsometry() * fingertip)), 1e-9);
        EXPECT_LT(maxAbsDiff(fingertip_moved, Eigen::Vector3d(iso * Eigen::Vector3d(0.0, 0.01, 0.045 + 0.0584 - 0.1034))), 1e-9);
    }
}

// The reaching tasks of the inverse-kinematics tutorials (inverse_kinematics and inverse_kinematics_<tool>_<target>):
// each target is placed by the tool at a random configuration (seed 7), each solve starts from the Panda's "ready"
// configuration with the default options, and the solution is verified without gafro's kinematics, with the
// Panda's Denavit-Hartenberg chain (Eigen only) and Euclidean geometry; the costs are checked against central
// differences at the start.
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
