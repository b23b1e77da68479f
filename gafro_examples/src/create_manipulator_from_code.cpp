// Tutorial 8: a Manipulator from a System built in code.
//
// A Manipulator<T, N> is a System whose N moving joints form one chain from the root link to an
// end-effector joint. It takes the system by value and the name of that joint; joint vectors, Jacobians
// and matrices become fixed-size Eigen types, and every algorithm runs without allocation.
//   getEEMotor(q)                 pose of the end-effector frame (child link of the EE joint)
//   getEEGeometricJacobian(q)     spatial Jacobian at the base origin: column i is the screw of joint i,
//                                 rows (e12, e13, e23, e1i, e2i, e3i) as in Motor::Generator and Twist,
//                                 i.e. angular velocity (wz, -wy, wx) and velocity v0 of the point at the
//                                 base origin: the twist of the end effector is J dq
//   getEEFrameJacobian(q)         the same screws seen from the end-effector frame (body Jacobian)
//   getEEWorldAlignedJacobian(q)  [v of the EE origin; w] in base axes (KDL / Pinocchio convention)
//   getEEAnalyticJacobian(q)      d(motor coefficients) / dq
// The spatial twist is the logarithm of the small motion M(q + dq) ~M(q) divided by dt, and the body
// twist that of ~M(q) M(q + dq): central finite differences of getEEMotor check every Jacobian.
//
// This program turns the planar arm of tutorial 6 into a Manipulator<double, 3> and compares its
// kinematics with the closed-form planar formulas and finite differences, and its mass matrix and
// gravity torques with the closed forms of a chain of uniform rods.

#include "example_support.hpp"

#include <gafro/robot.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <exception>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace gafro;
using examples::ErrorLog;
using examples::maxAbsDiff;

namespace
{
    constexpr double base_height = 0.1;
    const std::vector<double> lengths{ 0.5, 0.4, 0.3 };
    const std::vector<double> masses{ 2.0, 1.5, 1.0 };
    constexpr double rod_radius = 0.02;

    /// A uniform rod of length l and mass m along the x axis of its link frame.
    Inertia<double> rod(double m, double l)
    {
        const double axial = 0.5 * m * rod_radius * rod_radius;
        const double transverse = m * (3.0 * rod_radius * rod_radius + l * l) / 12.0;
        return Inertia<double>(m, Eigen::Vector3d(0.5 * l, 0.0, 0.0), Eigen::Vector3d(axial, transverse, transverse).asDiagonal().toDenseMatrix());
    }

    /// The planar arm of tutorial 6: three revolute joints about z and a fixed tool joint whose frame has
    /// its z axis along the last link.
    System<double> makePlanarArm()
    {
        System<double> system("planar_arm");
        system.addLink(Link<double>("base"));
        for (int k = 0; k < 3; ++k)
        {
            Link<double> link("link" + std::to_string(k + 1));
            link.setInertia(rod(masses[k], lengths[k]));
            system.addLink(link);
        }
        system.addLink(Link<double>("tool"));

        const JointLimits<double> limits{ .lower = -2.8, .upper = 2.8, .velocity = 2.0, .effort = 50.0 };
        for (int k = 0; k < 3; ++k)
        {
            RevoluteJoint<double> joint("joint" + std::to_string(k + 1));
            const Eigen::Vector3d offset = k == 0 ? Eigen::Vector3d(0.0, 0.0, base_height) : Eigen::Vector3d(lengths[k - 1], 0.0, 0.0);
            joint.setFrame(Motor<double>(Translator<double>(offset)));
            joint.setAxis(Eigen::Vector3d::UnitZ());
            joint.setLimits(limits);
            joint.setParentLink(k == 0 ? "base" : "link" + std::to_string(k));
            joint.setChildLink("link" + std::to_string(k + 1));
            system.addJoint(joint);
        }
        FixedJoint<double> tool_joint("tool_joint");
        tool_joint.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(lengths[2], 0.0, 0.0)),
                                          Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitY(), 0.5 * std::numbers::pi)));
        tool_joint.setParentLink("link3");
        tool_joint.setChildLink("tool");
        system.addJoint(tool_joint);
        system.finalize();
        return system;
    }

    using Arm = Manipulator<double, 3>;

    /// Closed-form planar kinematics: joint positions p_1..p_3, the tool position p_4 and the link angles
    /// a_k = q_1 + ... + q_k.
    struct PlanarKinematics
    {
        std::vector<Eigen::Vector3d> joints;  // p_1, p_2, p_3
        Eigen::Vector3d tool;
        std::vector<double> angles;  // a_1, a_2, a_3

        explicit PlanarKinematics(const Eigen::Vector3d &q)
        {
            Eigen::Vector3d p(0.0, 0.0, base_height);
            double a = 0.0;
            for (int k = 0; k < 3; ++k)
            {
                joints.push_back(p);
                a += q(k);
                angles.push_back(a);
                p += lengths[k] * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
            }
            tool = p;
        }

        /// Rz(a_3) Ry(pi/2): the tool rotation.
        Eigen::Matrix3d toolRotation() const
        {
            const double c = std::cos(angles[2]), s = std::sin(angles[2]);
            Eigen::Matrix3d r;
            r << 0.0, -s, c, 0.0, c, s, -1.0, 0.0, 0.0;
            return r;
        }

        /// Centre of mass of link k (0-based): the middle of the rod.
        Eigen::Vector3d centerOfMass(int k) const
        {
            return joints[k] + 0.5 * lengths[k] * Eigen::Vector3d(std::cos(angles[k]), std::sin(angles[k]), 0.0);
        }

        /// Linear velocity Jacobian of a point x rigidly attached to link k: column j <= k is z x (x - p_j).
        Eigen::Matrix3d pointJacobian(const Eigen::Vector3d &x, int k) const
        {
            Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
            for (int i = 0; i <= k; ++i)
            {
                j.col(i) = Eigen::Vector3d::UnitZ().cross(x - joints[i]);
            }
            return j;
        }

        /// The spatial Jacobian at the base origin in the generator layout: column i is
        /// (wz, -wy, wx, v0) = (1, 0, 0, -z x p_i) for the unit rotation about z through p_i.
        Eigen::Matrix<double, 6, 3> geometricJacobian() const
        {
            Eigen::Matrix<double, 6, 3> j;
            for (int i = 0; i < 3; ++i)
            {
                const Eigen::Vector3d v0 = -Eigen::Vector3d::UnitZ().cross(joints[i]);
                j.col(i) << 1.0, 0.0, 0.0, v0;
            }
            return j;
        }

        /// Mass matrix of the rods: sum_k m_k Jv_k^T Jv_k + Izz_k Jw_k^T Jw_k, with Jw_k = (1, .., 1, 0, ..).
        Eigen::Matrix3d massMatrix() const
        {
            Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
            for (int k = 0; k < 3; ++k)
            {
                const Eigen::Matrix3d jv = pointJacobian(centerOfMass(k), k);
                Eigen::RowVector3d jw = Eigen::RowVector3d::Zero();
                jw.head(k + 1).setOnes();
                const double izz = masses[k] * (3.0 * rod_radius * rod_radius + lengths[k] * lengths[k]) / 12.0;
                m += masses[k] * jv.transpose() * jv + izz * jw.transpose() * jw;
            }
            return m;
        }

        /// Gravity torques dV/dq for the potential V = -sum_k m_k g . c_k.
        Eigen::Vector3d gravityTorques(const Eigen::Vector3d &gravity) const
        {
            Eigen::Vector3d tau = Eigen::Vector3d::Zero();
            for (int k = 0; k < 3; ++k)
            {
                tau -= masses[k] * pointJacobian(centerOfMass(k), k).transpose() * gravity;
            }
            return tau;
        }
    };

    Motor<double>::Generator::GBase::Parameters logOf(const Motor<double> &m)
    {
        return m.log().vector();
    }

    /// Central differences of the end-effector motion: spatial twists log(M(q +- h e_i) ~M(q)) / (+-h),
    /// body twists log(~M(q) M(q +- h e_i)) / (+-h) and the derivative of the motor coefficients.
    struct FiniteDifferences
    {
        Eigen::Matrix<double, 6, 3> spatial, body;
        Eigen::Matrix<double, 8, 3> coefficients;

        FiniteDifferences(const Arm &arm, const Arm::Vector &q, double h)
        {
            const Motor<double> m = arm.getEEMotor(q);
            const Motor<double> m_reverse(m.reverse());
            for (int i = 0; i < 3; ++i)
            {
                const Arm::Vector dq = h * Arm::Vector::Unit(i);
                const Motor<double> plus = arm.getEEMotor(q + dq), minus = arm.getEEMotor(q - dq);
                spatial.col(i) = (logOf(Motor<double>(plus * m_reverse)) - logOf(Motor<double>(minus * m_reverse))) / (2.0 * h);
                body.col(i) = (logOf(Motor<double>(m_reverse * plus)) - logOf(Motor<double>(m_reverse * minus))) / (2.0 * h);
                coefficients.col(i) = (plus.vector() - minus.vector()) / (2.0 * h);
            }
        }
    };

    std::string str(const Eigen::Vector3d &v)
    {
        // (rounding-level values, such as -1e-17, print as 0)
        const auto clean = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
        return "(" + std::to_string(clean(v.x())) + ", " + std::to_string(clean(v.y())) + ", " + std::to_string(clean(v.z())) + ")";
    }
}  // namespace

int main()
{
    ErrorLog log;
    try
    {
        std::cout << "=== The planar arm as a Manipulator<double, 3> ===\n";
        const Arm arm(makePlanarArm(), "tool_joint");
        std::cout << "end-effector joint: " << arm.getEEJoint() << " (EE frame: link '" << arm.getJoint(arm.getEEJoint()).getChildLink() << "')\n";
        std::cout << "degrees of freedom: " << arm.getDoF() << "\n";
        std::cout << "joint limits: min " << arm.getJointLimitsMin().transpose() << ", max " << arm.getJointLimitsMax().transpose() << "\n";
        log.add("limits = [-2.8, 2.8]", std::max(maxAbsDiff(arm.getJointLimitsMin(), Arm::Vector::Constant(-2.8)),
                                                 maxAbsDiff(arm.getJointLimitsMax(), Arm::Vector::Constant(2.8))));
        // A Manipulator of the wrong size is refused.
        try
        {
            const Manipulator<double, 2> wrong(makePlanarArm(), "tool_joint");
            std::cout << "Manipulator<double, 2> accepted a 3-joint chain\n";
            log.add("Manipulator<double, 2> refuses the 3-joint chain (0: refused)", std::numeric_limits<double>::infinity());
        }
        catch (const std::invalid_argument &error)
        {
            std::cout << "Manipulator<double, 2>: " << error.what() << "\n";
            log.add("Manipulator<double, 2> refuses the 3-joint chain (0: refused)", 0.0);
        }

        std::vector<Arm::Vector> configurations{ Arm::Vector(0.0, 0.0, 0.0), Arm::Vector(0.3, -0.8, 1.2), Arm::Vector(-1.1, 2.0, -0.4) };
        // Random configurations within the limits (the same for the same seed).
        for (const std::uint64_t seed : { 7u, 42u })
        {
            const Arm::Vector q = arm.getRandomConfiguration(seed);
            const bool inside = (q.array() >= arm.getJointLimitsMin().array()).all() && (q.array() <= arm.getJointLimitsMax().array()).all();
            std::cout << "getRandomConfiguration(" << seed << "): " << q.transpose() << "\n";
            log.add("random configuration within the limits (0: yes)", inside ? 0.0 : std::numeric_limits<double>::infinity());
            configurations.push_back(q);
        }

        for (const Arm::Vector &q : configurations)
        {
            std::cout << "\n=== q = " << q.transpose() << " ===\n";
            const PlanarKinematics planar(q);

            // End-effector pose.
            const Motor<double> ee = arm.getEEMotor(q);
            std::cout << "EE motor: " << ee << "\n";
            std::cout << "EE position " << str(ee.getTranslation()) << ", closed form " << str(planar.tool) << "\n";
            log.add("EE position against the planar closed form", maxAbsDiff(ee.getTranslation(), planar.tool));
            log.add("EE rotation against Rz(q1 + q2 + q3) Ry(pi/2)", maxAbsDiff(ee.getRotor().toRotationMatrix(), planar.toolRotation()));
            // The frame of joint i (its child link) at q.
            log.add("frame of joint 3 against the closed form", maxAbsDiff(arm.getJointMotor(2, q).getTranslation(), planar.joints[2]));

            // Jacobians.
            const Arm::GeometricJacobian J = arm.getEEGeometricJacobian(q);
            std::cout << "geometric Jacobian (rows e12, e13, e23, e1i, e2i, e3i):\n" << J.unaryExpr([](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; }) << "\n";
            log.add("geometric Jacobian against the closed form (1, 0, 0, -z x p_i)", maxAbsDiff(J, planar.geometricJacobian()));
            const FiniteDifferences fd(arm, q, 1e-5);
            log.add("geometric Jacobian against log(M(q + h e_i) ~M(q)) / h", maxAbsDiff(J, fd.spatial));
            log.add("frame Jacobian against log(~M(q) M(q + h e_i)) / h", maxAbsDiff(arm.getEEFrameJacobian(q), fd.body));
            log.add("analytic Jacobian against d(motor coefficients) / dq", maxAbsDiff(arm.getEEAnalyticJacobian(q), fd.coefficients));
            // World aligned: the tool origin moves with z x (p_tool - p_i), the angular velocity is z.
            Eigen::Matrix<double, 6, 3> world_aligned;
            for (int i = 0; i < 3; ++i)
            {
                world_aligned.col(i) << Eigen::Vector3d::UnitZ().cross(planar.tool - planar.joints[i]), Eigen::Vector3d::UnitZ();
            }
            log.add("world-aligned Jacobian against z x (p_tool - p_i); z", maxAbsDiff(arm.getEEWorldAlignedJacobian(q), world_aligned));

            // Dynamics of the rods: the mass matrix and, for an arm mounted on a wall (gravity along -y in
            // the plane of motion), the gravity torques.
            const Arm::Matrix M = arm.getMassMatrix(q);
            std::cout << "mass matrix:\n" << M << "\n";
            log.add("mass matrix against sum m Jv^T Jv + Izz Jw^T Jw", maxAbsDiff(M, planar.massMatrix()));
            const Eigen::Vector3d gravity(0.0, -9.81, 0.0);
            const Arm::Vector g = arm.computeJointTorques(q, Arm::Vector::Zero(), Arm::Vector::Zero(), gravity);
            std::cout << "gravity torques (gravity along -y): " << g.transpose() << "\n";
            log.add("gravity torques against -sum m Jv^T g", maxAbsDiff(g, planar.gravityTorques(gravity)));
            // With gravity along -z (normal to the plane) the revolute joints about z carry no load.
            log.add("no gravity torques for gravity along -z",
                    arm.computeJointTorques(q, Arm::Vector::Zero(), Arm::Vector::Zero()).cwiseAbs().maxCoeff());
        }
    }
    catch (const std::exception &error)
    {
        std::cout << "error: " << error.what() << "\n";
        log.max_error = std::numeric_limits<double>::infinity();
    }

    const double max_error = std::isnan(log.max_error) ? std::numeric_limits<double>::infinity() : log.max_error;
    std::cout << "check create_manipulator_from_code: max error " << max_error << std::endl;
    return max_error < 1e-6 ? 0 : 1;
}
