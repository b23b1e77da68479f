// A planar arm of three uniform rods built in code, the kind of system the tutorials create_system_from_code and
// create_manipulator_from_code build, against the closed forms of planar kinematics and of a chain of rods: link
// poses, Jacobians (and finite differences of the end-effector motion), mass matrix and gravity torques.
#include <gafro/robot.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace gafro;

namespace
{
    constexpr double base_height = 0.1;  // of the first joint above the base link
    const double lengths[3] = { 0.5, 0.4, 0.3 };
    const double masses[3] = { 2.0, 1.5, 1.0 };
    constexpr double rod_radius = 0.02;
    constexpr double tol = 1e-9;

    template <class A, class B>
    double maxAbsDiff(const A &a, const B &b)
    {
        return (a - b).cwiseAbs().maxCoeff();
    }

    /// A uniform rod of length l and mass m along the x axis of its link frame.
    Inertia<double> rod(double m, double l)
    {
        const double axial = 0.5 * m * rod_radius * rod_radius, transverse = m * (3.0 * rod_radius * rod_radius + l * l) / 12.0;
        return Inertia<double>(m, Eigen::Vector3d(0.5 * l, 0.0, 0.0), Eigen::Vector3d(axial, transverse, transverse).asDiagonal().toDenseMatrix());
    }

    /// base -> joint1 -> link1 -> joint2 -> link2 -> joint3 -> link3 -> tool_joint -> tool; the joints turn
    /// about z, the tool frame sits at the tip of link3 with its z axis along the link. Not finalized.
    System<double> planarArm()
    {
        System<double> system("planar_arm");
        system.addLink(Link<double>("base"));
        for (int k = 0; k < 3; ++k)
        {
            Link<double> link("link" + std::to_string(k + 1));
            link.setInertia(rod(masses[k], lengths[k]));
            system.addLink(link);
            RevoluteJoint<double> joint("joint" + std::to_string(k + 1));
            joint.setFrame(Motor<double>(Translator<double>(k == 0 ? Eigen::Vector3d(0.0, 0.0, base_height) : Eigen::Vector3d(lengths[k - 1], 0.0, 0.0))));
            joint.setAxis(Eigen::Vector3d::UnitZ());
            joint.setLimits(JointLimits<double>{ .lower = -2.8, .upper = 2.8, .velocity = 2.0, .effort = 50.0 });
            joint.setParentLink(k == 0 ? "base" : "link" + std::to_string(k));
            joint.setChildLink("link" + std::to_string(k + 1));
            system.addJoint(joint);
        }
        system.addLink(Link<double>("tool"));
        FixedJoint<double> tool_joint("tool_joint");
        tool_joint.setFrame(Motor<double>(Translator<double>(Eigen::Vector3d(lengths[2], 0.0, 0.0)),
                                          Rotor<double>::fromAxisAngle(Eigen::Vector3d::UnitY(), 0.5 * std::numbers::pi)));
        system.addJoint(tool_joint);
        system.setJointParent("tool_joint", "link3");
        system.setJointChild("tool_joint", "tool");
        return system;
    }

    System<double> finalized(System<double> system)
    {
        system.finalize();
        return system;
    }

    /// Closed-form planar kinematics: joint positions p_1..p_3, the tool position, the link angles a_k = q_1 + .. + q_k.
    struct Planar
    {
        std::vector<Eigen::Vector3d> joints;
        std::vector<double> angles;
        Eigen::Vector3d tool;

        explicit Planar(const Eigen::Vector3d &q)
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

        /// The frame of link k (1..3) at its joint, Rz(a_k); the tool frame Rz(a_3) Ry(pi/2) at the tip; k = 0 the base.
        Eigen::Isometry3d linkPose(int k) const
        {
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            if (k == 0)
            {
                return t;
            }
            const double a = angles[std::min(k, 3) - 1];
            t.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            t.translation() = joints[std::min(k, 3) - 1];
            if (k == 4)
            {
                const double c = std::cos(a), s = std::sin(a);
                t.linear() << 0.0, -s, c, 0.0, c, s, -1.0, 0.0, 0.0;
                t.translation() = tool;
            }
            return t;
        }

        Eigen::Vector3d centerOfMass(int k) const
        {
            return joints[k] + 0.5 * lengths[k] * Eigen::Vector3d(std::cos(angles[k]), std::sin(angles[k]), 0.0);
        }

        /// The linear velocity Jacobian of a point x of link k: column j <= k is z x (x - p_j).
        Eigen::Matrix3d pointJacobian(const Eigen::Vector3d &x, int k) const
        {
            Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
            for (int i = 0; i <= k; ++i)
            {
                j.col(i) = Eigen::Vector3d::UnitZ().cross(x - joints[i]);
            }
            return j;
        }

        /// sum_k m_k Jv_k^T Jv_k + Izz_k Jw_k^T Jw_k with Jw_k = (1, .., 1, 0, ..).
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

        /// dV/dq of the potential V = -sum_k m_k g . c_k.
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

    std::vector<Eigen::Vector3d> configurations()
    {
        return { Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.5 * std::numbers::pi, 0.0, 0.0), Eigen::Vector3d(0.3, -0.8, 1.2),
                 Eigen::Vector3d(-1.1, 2.0, -0.4) };
    }

    bool rejected(System<double> system)
    {
        try
        {
            system.finalize();
        }
        catch (const SystemError &)
        {
            return !system.isFinalized();
        }
        return false;
    }
}  // namespace

TEST(ClosedFormArm, LinkPosesAreThoseOfPlanarKinematics)
{
    const System<double> arm = finalized(planarArm());
    EXPECT_EQ(arm.getRootLink(), "base");
    EXPECT_EQ(arm.getDoF(), 3);
    EXPECT_EQ(arm.getJointNames(), (std::vector<std::string>{ "joint1", "joint2", "joint3" }));
    double total_mass = 0.0;
    for (const Link<double> &link : arm.getLinks())
    {
        total_mass += link.getInertia().mass();
    }
    EXPECT_NEAR(total_mass, 4.5, 1e-12);
    const std::vector<std::string> names{ "base", "link1", "link2", "link3", "tool" };
    for (const Eigen::Vector3d &q3 : configurations())
    {
        const System<double>::Vector q = q3;
        const Planar planar(q3);
        for (int k = 0; k < 5; ++k)
        {
            EXPECT_LT(maxAbsDiff(arm.computeLinkMotor(names[k], q).toIsometry().matrix(), planar.linkPose(k).matrix()), tol) << names[k];
        }
        // The tool at (l1 c1 + l2 c12 + l3 c123, l1 s1 + l2 s12 + l3 s123, h).
        const double a1 = q3(0), a2 = q3(0) + q3(1), a3 = q3.sum();
        const Eigen::Vector3d tool(lengths[0] * std::cos(a1) + lengths[1] * std::cos(a2) + lengths[2] * std::cos(a3),
                                   lengths[0] * std::sin(a1) + lengths[1] * std::sin(a2) + lengths[2] * std::sin(a3), base_height);
        EXPECT_LT(maxAbsDiff(arm.computeLinkMotor("tool", q).getTranslation(), tool), tol);
        // computeLinkMotors: all at once, in the order of getLinks().
        const std::vector<Motor<double>> all = arm.computeLinkMotors(q);
        ASSERT_EQ(all.size(), arm.getLinks().size());
        for (std::size_t k = 0; k < all.size(); ++k)
        {
            const auto at = std::find(names.begin(), names.end(), arm.getLinks()[k].getName());
            ASSERT_NE(at, names.end());
            EXPECT_LT(maxAbsDiff(all[k].toIsometry().matrix(), planar.linkPose(int(at - names.begin())).matrix()), tol);
        }
    }
    // One joint's motion: link2 in the frame of link1 is translate(l1) Rz(q).
    Eigen::Isometry3d joint2 = Eigen::Isometry3d::Identity();
    joint2.translate(Eigen::Vector3d(lengths[0], 0.0, 0.0)).rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
    EXPECT_LT(maxAbsDiff(arm.getJoint("joint2").getMotor(0.7).toIsometry().matrix(), joint2.matrix()), tol);
}

TEST(ClosedFormArm, ALinkWithTwoParentJointsIsRejected)
{
    // (A missing child link, an unattached link and an impossible inertia: SystemValidation.EachViolationNamesTheElement.)
    System<double> two_parents = planarArm();
    FixedJoint<double> extra("extra_joint");
    extra.setParentLink("base");
    extra.setChildLink("link3");
    two_parents.addJoint(extra);
    EXPECT_TRUE(rejected(two_parents));
    EXPECT_FALSE(rejected(planarArm()));
}

TEST(ClosedFormArm, ManipulatorKinematicsAgainstClosedFormsAndFiniteDifferences)
{
    using Arm = Manipulator<double, 3>;
    const Arm arm(finalized(planarArm()), "tool_joint");
    EXPECT_EQ(arm.getJoint(arm.getEEJoint()).getChildLink(), "tool");
    EXPECT_EQ(arm.getJointLimitsMin(), Arm::Vector::Constant(-2.8));
    EXPECT_EQ(arm.getJointLimitsMax(), Arm::Vector::Constant(2.8));
    EXPECT_THROW((Manipulator<double, 2>(finalized(planarArm()), "tool_joint")), std::invalid_argument);

    std::vector<Arm::Vector> qs;
    for (const Eigen::Vector3d &q : configurations())
    {
        qs.push_back(q);
    }
    for (const std::uint64_t seed : { 7u, 42u })
    {
        const Arm::Vector q = arm.getRandomConfiguration(seed);
        EXPECT_TRUE((q.array() >= -2.8).all() && (q.array() <= 2.8).all()) << q.transpose();
        qs.push_back(q);
    }
    const double h = 1e-5;
    for (const Arm::Vector &q : qs)
    {
        const Planar planar(q);
        const Motor<double> ee = arm.getEEMotor(q);
        EXPECT_LT(maxAbsDiff(ee.toIsometry().matrix(), planar.linkPose(4).matrix()), tol);
        EXPECT_LT(maxAbsDiff(arm.getJointMotor(2, q).getTranslation(), planar.joints[2]), tol);

        // World: column i is the unit rotation about z through p_i, (w, v) = (z, -z x p_i).
        const Arm::GeometricJacobian world = arm.getEEGeometricJacobian(q);
        Arm::GeometricJacobian aligned_expected;
        for (int i = 0; i < 3; ++i)
        {
            EXPECT_LT(maxAbsDiff(world.col(i), ScrewLayout<double>::coefficients(Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ().cross(planar.joints[i]))),
                      tol);
            aligned_expected.col(i) << Eigen::Vector3d::UnitZ().cross(planar.tool - planar.joints[i]), Eigen::Vector3d::UnitZ();
        }
        // World aligned, as (v, w): the tool origin moves with z x (p_tool - p_i).
        EXPECT_LT(maxAbsDiff(ScrewLayout<double>::toLinearAngular(arm.getJacobian(q, ReferenceFrame::local_world_aligned)), aligned_expected), tol);
        // Spatial twists log(M(q + h e_i) ~M(q)) / h, body twists log(~M(q) M(q + h e_i)) / h, the motor coefficients' derivative.
        Arm::GeometricJacobian spatial, body;
        Arm::AnalyticJacobian coefficients;
        const Motor<double> reverse = ee.reverse();
        for (int i = 0; i < 3; ++i)
        {
            const Motor<double> plus = arm.getEEMotor(q + h * Arm::Vector::Unit(i)), minus = arm.getEEMotor(q - h * Arm::Vector::Unit(i));
            const Motor<double> spatial_plus = plus * reverse, spatial_minus = minus * reverse, body_plus = reverse * plus, body_minus = reverse * minus;
            spatial.col(i) = (spatial_plus.log().vector() - spatial_minus.log().vector()) / (2.0 * h);
            body.col(i) = (body_plus.log().vector() - body_minus.log().vector()) / (2.0 * h);
            coefficients.col(i) = (plus.vector() - minus.vector()) / (2.0 * h);
        }
        EXPECT_LT(maxAbsDiff(world, spatial), 1e-6);
        EXPECT_LT(maxAbsDiff(arm.getEEFrameJacobian(q), body), 1e-6);
        EXPECT_LT(maxAbsDiff(arm.getEEAnalyticJacobian(q), coefficients), 1e-6);
    }
}

TEST(ClosedFormArm, MassMatrixAndGravityTorquesOfTheRods)
{
    using Arm = Manipulator<double, 3>;
    const Arm arm(finalized(planarArm()), "tool_joint");
    std::vector<Arm::Vector> qs;
    for (const Eigen::Vector3d &q : configurations())
    {
        qs.push_back(q);
    }
    qs.push_back(arm.getRandomConfiguration(std::uint64_t(7)));
    const Arm::Vector zero = Arm::Vector::Zero();
    for (const Arm::Vector &q : qs)
    {
        const Planar planar(q);
        EXPECT_LT(maxAbsDiff(arm.getMassMatrix(q), planar.massMatrix()), tol);
        // Mounted on a wall: gravity along -y, in the plane of motion.
        const Eigen::Vector3d gravity(0.0, -9.81, 0.0);
        EXPECT_LT(maxAbsDiff(arm.computeJointTorques(q, zero, zero, gravity), planar.gravityTorques(gravity)), tol);
        // Gravity along -z, the joint axes, loads no joint.
        EXPECT_LT(arm.computeJointTorques(q, zero, zero).cwiseAbs().maxCoeff(), tol);
    }
}
