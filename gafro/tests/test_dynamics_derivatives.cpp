// The analytic derivatives of the dynamics (computeJointTorquesDerivatives, computeJointAccelerationsDerivatives,
// computeMinverse of System and Manipulator) against independent references: central finite differences of
// computeJointTorques and computeJointAccelerations, automatic differentiation of computeJointTorques
// (Eigen::AutoDiffScalar through System::cast), M^-1 M = 1 with M of getMassMatrix, and d ddq / d tau = M^-1. Over
// random states of the shipped Panda and UR5 (fixed-size manipulators and their systems), every real robot of
// robots/real (trees: Solo-12, NAO; followers: the Panda's second finger, NAO's hands; prismatic fingers) and a
// hand-made tree, and at the states that are special: q = 0, joints at pi, at rest, without gravity; in float too.
#include "random_configuration.hpp"
#include "test_support.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <gafro/robot.hpp>
#include <gafro/urdf.hpp>
#include <iostream>
#include <numbers>

using namespace gafro;
using gafro::test::AutoDiff;

namespace
{
    const std::string real_directory = std::string(GAFRO_TEST_DIRECTORY) + "/robots/real/";

    /// Random states per robot checked against automatic differentiation; the first finite_difference_states of them
    /// against central differences too.
    constexpr int automatic_states = 1000;
    constexpr int finite_difference_states = 200;
    /// The step of the central differences in q. In dq and tau the accelerations are a polynomial of degree two and
    /// one, which central differences of any step reproduce exactly: there a large step keeps the rounding small.
    constexpr double test_step = 1e-6;
    constexpr double polynomial_step = 1e-2;

    using Wrenches = std::map<std::string, Wrench<double>>;

    struct State
    {
        Eigen::VectorXd q, dq, ddq;
        Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
        Wrenches wrenches;
    };

    /// Whether every entry of `actual` is within relative * max(1, |expected entry|, scale * max |expected|) of
    /// `expected`. scale > 0 bounds the small entries of a matrix by its largest one (finite differences carry the
    /// rounding of the function's largest values into every entry).
    ::testing::AssertionResult agrees(const Eigen::MatrixXd &actual, const Eigen::MatrixXd &expected, double relative, double scale = 0)
    {
        if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
        {
            return ::testing::AssertionFailure() << "size " << actual.rows() << " x " << actual.cols() << ", expected " << expected.rows() << " x "
                                                 << expected.cols();
        }
        const double largest = expected.size() == 0 ? 0.0 : expected.cwiseAbs().maxCoeff();
        for (Eigen::Index i = 0; i < expected.rows(); ++i)
        {
            for (Eigen::Index j = 0; j < expected.cols(); ++j)
            {
                const double bound = relative * std::max({ 1.0, std::abs(expected(i, j)), scale * largest });
                if (!(std::abs(actual(i, j) - expected(i, j)) <= bound))
                {
                    return ::testing::AssertionFailure()
                           << "entry (" << i << ", " << j << ") is " << actual(i, j) << ", expected " << expected(i, j) << " within " << bound;
                }
            }
        }
        return ::testing::AssertionSuccess();
    }

    /// The condition number of a symmetric positive definite matrix.
    double condition(const Eigen::MatrixXd &m)
    {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m, Eigen::EigenvaluesOnly);
        return eigen.eigenvalues().maxCoeff() / std::max(eigen.eigenvalues().minCoeff(), 1e-300);
    }

    /// max(1, cond(M) / 1e4): rounding in M^-1 grows with the condition of M (NAO's hand joints move a few
    /// milligrams), so that bounds on quantities through M^-1 are widened by it beyond a condition of 1e4.
    double conditionFactor(const Eigen::MatrixXd &m)
    {
        return std::max(1.0, condition(m) / 1e4);
    }

    /// Central differences of f at x, a column per coordinate.
    template <class F>
    Eigen::MatrixXd centralDifferences(const F &f, const Eigen::VectorXd &x, double step = test_step)
    {
        const Eigen::VectorXd at = f(x);
        Eigen::MatrixXd j(at.size(), x.size());
        for (Eigen::Index c = 0; c < x.size(); ++c)
        {
            Eigen::VectorXd plus = x, minus = x;
            plus(c) += step;
            minus(c) -= step;
            j.col(c) = (f(plus) - f(minus)) / (2 * step);
        }
        return j;
    }

    /// The derivatives in q and dq of System::computeJointTorques (given ddq) or, with `accelerations`, of
    /// computeJointAccelerations (given the torques `third`) by automatic differentiation, six columns a pass (the width
    /// of the scalar): each pass seeds six coordinates of q, or of dq, with unit derivatives.
    std::pair<Eigen::MatrixXd, Eigen::MatrixXd> automaticDerivatives(const System<AutoDiff> &system, const State &s, const Eigen::VectorXd &third,
                                                                     bool accelerations)
    {
        const Eigen::Index n = s.q.size();
        std::map<std::string, Wrench<AutoDiff>> wrenches;
        for (const auto &[link, w] : s.wrenches)
        {
            wrenches.emplace(link, Wrench<AutoDiff>(test::cast<AutoDiff>(w.torque()), test::cast<AutoDiff>(w.force())));
        }
        const Eigen::Matrix<AutoDiff, 3, 1> gravity = test::cast<AutoDiff>(s.gravity);
        Eigen::MatrixXd by_q(n, n), by_dq(n, n);
        for (int seeded = 0; seeded < 2; ++seeded)
        {
            Eigen::MatrixXd &out = seeded == 0 ? by_q : by_dq;
            for (Eigen::Index first = 0; first < n; first += 6)
            {
                Eigen::Matrix<AutoDiff, Eigen::Dynamic, 1> q(n), dq(n), ddq(n);
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    const bool seed = i >= first && i < first + 6;
                    q(i) = seed && seeded == 0 ? AutoDiff(s.q(i), 6, static_cast<int>(i - first)) : AutoDiff(s.q(i));
                    dq(i) = seed && seeded == 1 ? AutoDiff(s.dq(i), 6, static_cast<int>(i - first)) : AutoDiff(s.dq(i));
                    ddq(i) = AutoDiff(third(i));
                }
                const Eigen::Matrix<AutoDiff, Eigen::Dynamic, 1> tau = accelerations ? system.computeJointAccelerations(q, dq, ddq, gravity, wrenches)
                                                                                     : system.computeJointTorques(q, dq, ddq, gravity, wrenches);
                for (Eigen::Index c = first; c < std::min<Eigen::Index>(n, first + 6); ++c)
                {
                    for (Eigen::Index r = 0; r < n; ++r)
                    {
                        out(r, c) = tau(r).derivatives()(c - first);
                    }
                }
            }
        }
        return { by_q, by_dq };
    }

    /// The torques' derivatives against central differences and, when `automatic` is given, automatic differentiation.
    void checkTorques(const System<double> &system, const System<AutoDiff> *automatic, const State &s)
    {
        const JointTorquesDerivatives<double> d = system.computeJointTorquesDerivatives(s.q, s.dq, s.ddq, s.gravity, s.wrenches);
        EXPECT_TRUE(agrees(d.tau, system.computeJointTorques(s.q, s.dq, s.ddq, s.gravity, s.wrenches), 1e-10, 1e-2)) << "tau";
        const auto of_q = [&](const Eigen::VectorXd &x) {
            return Eigen::VectorXd(system.computeJointTorques(x, s.dq, s.ddq, s.gravity, s.wrenches));
        };
        const auto of_dq = [&](const Eigen::VectorXd &x) {
            return Eigen::VectorXd(system.computeJointTorques(s.q, x, s.ddq, s.gravity, s.wrenches));
        };
        EXPECT_TRUE(agrees(d.dq, centralDifferences(of_q, s.q), 1e-6, 1e-2)) << "d tau / dq against central differences";
        EXPECT_TRUE(agrees(d.dv, centralDifferences(of_dq, s.dq), 1e-6, 1e-2)) << "d tau / d dq against central differences";
        if (automatic != nullptr)
        {
            const auto [by_q, by_dq] = automaticDerivatives(*automatic, s, s.ddq, false);
            EXPECT_TRUE(agrees(d.dq, by_q, 1e-9)) << "d tau / dq against automatic differentiation";
            EXPECT_TRUE(agrees(d.dv, by_dq, 1e-9)) << "d tau / d dq against automatic differentiation";
        }
    }

    /// M^-1 against M, and the accelerations' derivatives against central differences, in joint space and mapped by M
    /// into torques (where the rounding of a badly conditioned M does not enter).
    void checkAccelerations(const System<double> &system, const System<AutoDiff> *automatic, const State &s)
    {
        const Eigen::Index n = s.q.size();
        const Eigen::MatrixXd m = system.getMassMatrix(s.q);
        const double factor = conditionFactor(m);
        const Eigen::MatrixXd minv = system.computeMinverse(s.q);
        EXPECT_TRUE(agrees(minv * m, Eigen::MatrixXd::Identity(n, n), 1e-10 * factor)) << "M^-1 M, condition " << condition(m);
        EXPECT_TRUE(agrees(minv.transpose(), minv, 1e-10 * factor, 1)) << "M^-1 symmetric";
        const Eigen::VectorXd tau = system.computeJointTorques(s.q, s.dq, s.ddq, s.gravity, s.wrenches);
        const JointAccelerationsDerivatives<double> d = system.computeJointAccelerationsDerivatives(s.q, s.dq, tau, s.gravity, s.wrenches);
        EXPECT_TRUE(agrees(d.ddq, system.computeJointAccelerations(s.q, s.dq, tau, s.gravity, s.wrenches), 1e-12, 1)) << "ddq";
        EXPECT_TRUE(agrees(d.dtau, minv, 1e-10 * factor, 1)) << "d ddq / d tau against M^-1";
        const auto of_q = [&](const Eigen::VectorXd &x) {
            return Eigen::VectorXd(system.computeJointAccelerations(x, s.dq, tau, s.gravity, s.wrenches));
        };
        const auto of_dq = [&](const Eigen::VectorXd &x) {
            return Eigen::VectorXd(system.computeJointAccelerations(s.q, x, tau, s.gravity, s.wrenches));
        };
        const auto of_tau = [&](const Eigen::VectorXd &x) {
            return Eigen::VectorXd(system.computeJointAccelerations(s.q, s.dq, x, s.gravity, s.wrenches));
        };
        const Eigen::MatrixXd by_q = centralDifferences(of_q, s.q), by_dq = centralDifferences(of_dq, s.dq, polynomial_step),
                              by_tau = centralDifferences(of_tau, tau, polynomial_step);
        if (automatic != nullptr)
        {
            // The same recursion's rounding on both sides: 1e-9 relative, as for the torques, widened by M's condition.
            const auto [ad_q, ad_dq] = automaticDerivatives(*automatic, s, tau, true);
            EXPECT_TRUE(agrees(d.dq, ad_q, 1e-9 * factor)) << "d ddq / dq against automatic differentiation";
            EXPECT_TRUE(agrees(d.dv, ad_dq, 1e-9 * factor)) << "d ddq / d dq against automatic differentiation";
        }
        EXPECT_TRUE(agrees(d.dq, by_q, 1e-6 * factor, 1)) << "d ddq / dq against central differences";
        EXPECT_TRUE(agrees(d.dv, by_dq, 1e-6 * factor, 1)) << "d ddq / d dq against central differences";
        EXPECT_TRUE(agrees(d.dtau, by_tau, 1e-6 * factor, 1)) << "d ddq / d tau against central differences";
        EXPECT_TRUE(agrees(m * d.dq, m * by_q, 1e-6, 1)) << "M d ddq / dq against central differences";
        EXPECT_TRUE(agrees(m * d.dv, m * by_dq, 1e-6, 1)) << "M d ddq / d dq against central differences";
    }

    void checkState(const System<double> &system, const System<AutoDiff> *automatic, const State &s, const std::string &label)
    {
        SCOPED_TRACE(label);
        checkTorques(system, automatic, s);
        checkAccelerations(system, automatic, s);
    }

    using gafro::test::randomConfiguration;

    Eigen::VectorXd randomVector(Eigen::Index n, std::mt19937 &rng, double range = 2.0)
    {
        std::uniform_real_distribution<double> u(-range, range);
        Eigen::VectorXd v(n);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            v(i) = u(rng);
        }
        return v;
    }

    Wrench<double> randomWrench(std::mt19937 &rng, double size)
    {
        return Wrench<double>(Eigen::Vector3d(size * randomVector(3, rng, 1.0)), Eigen::Vector3d(size * randomVector(3, rng, 1.0)));
    }

    /// A random state, with small wrenches on the child links of the first and the last moving joint.
    State randomState(const System<double> &system, std::mt19937 &rng)
    {
        State s;
        s.q = randomConfiguration(system, rng);
        s.dq = randomVector(system.getDoF(), rng);
        s.ddq = randomVector(system.getDoF(), rng);
        const std::vector<std::string> &moving = system.getMovingJointNames();
        s.wrenches[system.getJoint(moving.front()).getChildLink()] = randomWrench(rng, 0.5);
        s.wrenches[system.getJoint(moving.back()).getChildLink()] = randomWrench(rng, 0.1);
        return s;
    }

    /// The derivatives and M^-1 of a state against automatic differentiation and M only (the states beyond the first
    /// finite_difference_states).
    void checkAgainstAutomatic(const System<double> &system, const System<AutoDiff> &automatic, const State &s, const std::string &label)
    {
        SCOPED_TRACE(label);
        const JointTorquesDerivatives<double> d = system.computeJointTorquesDerivatives(s.q, s.dq, s.ddq, s.gravity, s.wrenches);
        const auto [by_q, by_dq] = automaticDerivatives(automatic, s, s.ddq, false);
        EXPECT_TRUE(agrees(d.dq, by_q, 1e-9)) << "d tau / dq against automatic differentiation";
        EXPECT_TRUE(agrees(d.dv, by_dq, 1e-9)) << "d tau / d dq against automatic differentiation";
        const Eigen::MatrixXd m = system.getMassMatrix(s.q);
        const double factor = conditionFactor(m);
        const JointAccelerationsDerivatives<double> a = system.computeJointAccelerationsDerivatives(s.q, s.dq, d.tau, s.gravity, s.wrenches);
        EXPECT_TRUE(agrees(a.dtau * m, Eigen::MatrixXd::Identity(m.rows(), m.cols()), 1e-10 * factor)) << "M^-1 M";
        const auto [ad_q, ad_dq] = automaticDerivatives(automatic, s, d.tau, true);
        EXPECT_TRUE(agrees(a.dq, ad_q, 1e-9 * factor)) << "d ddq / dq against automatic differentiation";
        EXPECT_TRUE(agrees(a.dv, ad_dq, 1e-9 * factor)) << "d ddq / d dq against automatic differentiation";
    }

    void checkRandomStates(const System<double> &system, const std::string &name, unsigned seed)
    {
        std::cout << "[          ] " << name << ": " << automatic_states << " random states (" << finite_difference_states
                  << " with finite differences), " << system.getDoF() << " degrees of freedom\n";
        const System<AutoDiff> automatic = system.cast<AutoDiff>();
        std::mt19937 rng(seed);
        for (int k = 0; k < automatic_states; ++k)
        {
            const std::string label = name + ", state " + std::to_string(k);
            if (k < finite_difference_states)
            {
                checkState(system, &automatic, randomState(system, rng), label);
            }
            else
            {
                checkAgainstAutomatic(system, automatic, randomState(system, rng), label);
            }
            if (::testing::Test::HasFailure())
            {
                return;  // the first state that fails says it; the others would repeat it
            }
        }
    }

    /// The fixed-size overloads of a manipulator against its System's functions (the end-effector wrench a link
    /// wrench there), and the System's against the references: finite differences for the first
    /// finite_difference_states states, automatic differentiation for `automatic_count`.
    template <int N>
    void checkManipulator(const Manipulator<double, N> &robot, const std::string &name, int automatic_count)
    {
        using Vector = Eigen::Matrix<double, N, 1>;
        const System<double> &system = robot;
        const System<AutoDiff> automatic = system.cast<AutoDiff>();
        const std::string end_effector = robot.getJoint(robot.getEEJoint()).getChildLink();
        const int states = std::max(finite_difference_states, automatic_count);
        std::cout << "[          ] " << name << ": " << states << " random states (" << finite_difference_states << " with finite differences)\n";
        std::mt19937 rng(11);
        for (int k = 0; k < states; ++k)
        {
            SCOPED_TRACE(name + ", state " + std::to_string(k));
            const Vector q = robot.getRandomConfiguration(rng);
            const Vector dq = randomVector(N, rng), ddq = randomVector(N, rng);
            const Wrench<double> wrench = randomWrench(rng, 2.0);
            const Eigen::Vector3d gravity(0, 0, -9.81);
            State s;
            s.q = q;
            s.dq = dq;
            s.ddq = ddq;
            s.wrenches[end_effector] = wrench;
            const JointTorquesDerivatives<double, N> fixed = robot.computeJointTorquesDerivatives(q, dq, ddq, gravity, &wrench);
            const JointTorquesDerivatives<double> dynamic = system.computeJointTorquesDerivatives(s.q, s.dq, s.ddq, s.gravity, s.wrenches);
            ASSERT_TRUE(agrees(fixed.tau, dynamic.tau, 1e-12, 1e-2));
            ASSERT_TRUE(agrees(fixed.dq, dynamic.dq, 1e-12, 1e-2));
            ASSERT_TRUE(agrees(fixed.dv, dynamic.dv, 1e-12, 1e-2));
            ASSERT_TRUE(agrees(fixed.tau, robot.computeJointTorques(q, dq, ddq, gravity, &wrench), 1e-10, 1e-2));
            const JointTorquesDerivatives<double, N> plain = robot.computeJointTorquesDerivatives(q, dq, ddq);
            ASSERT_TRUE(agrees(plain.dq, system.computeJointTorquesDerivatives(s.q, s.dq, s.ddq).dq, 1e-12, 1e-2)) << "without a wrench";
            const Vector tau = robot.computeJointTorques(q, dq, ddq, gravity, &wrench);
            const JointAccelerationsDerivatives<double, N> forward = robot.computeJointAccelerationsDerivatives(q, dq, tau, gravity, &wrench);
            const JointAccelerationsDerivatives<double> forward_dynamic = system.computeJointAccelerationsDerivatives(s.q, s.dq, Eigen::VectorXd(tau),
                                                                                                                      s.gravity, s.wrenches);
            ASSERT_TRUE(agrees(forward.ddq, robot.computeJointAccelerations(q, dq, tau, gravity, &wrench), 1e-12, 1));
            ASSERT_TRUE(agrees(forward.dq, forward_dynamic.dq, 1e-12, 1));
            ASSERT_TRUE(agrees(forward.dv, forward_dynamic.dv, 1e-12, 1));
            ASSERT_TRUE(agrees(forward.dtau, forward_dynamic.dtau, 1e-12, 1));
            ASSERT_TRUE(agrees(robot.computeMinverse(q), system.computeMinverse(s.q), 1e-12, 1));
            ASSERT_TRUE(agrees(robot.computeJointAccelerationsDerivatives(q, dq, tau).dq,
                               system.computeJointAccelerationsDerivatives(s.q, s.dq, Eigen::VectorXd(tau)).dq, 1e-12, 1))
              << "without a wrench";
            if (k < finite_difference_states)
            {
                checkState(system, k < automatic_count ? &automatic : nullptr, s, "the system");
            }
            else
            {
                const auto [by_q, by_dq] = automaticDerivatives(automatic, s, s.ddq, false);
                ASSERT_TRUE(agrees(fixed.dq, by_q, 1e-9)) << "d tau / dq against automatic differentiation";
                ASSERT_TRUE(agrees(fixed.dv, by_dq, 1e-9)) << "d tau / d dq against automatic differentiation";
                const auto [ddq_by_q, ddq_by_dq] = automaticDerivatives(automatic, s, Eigen::VectorXd(tau), true);
                ASSERT_TRUE(agrees(forward.dq, ddq_by_q, 1e-9)) << "d ddq / dq against automatic differentiation";
                ASSERT_TRUE(agrees(forward.dv, ddq_by_dq, 1e-9)) << "d ddq / d dq against automatic differentiation";
            }
            if (::testing::Test::HasFailure())
            {
                return;
            }
        }
    }

    Link<double> body(const std::string &name, double mass, const Eigen::Vector3d &com, const Eigen::Vector3d &moments)
    {
        Link<double> l(name);
        l.setInertia(Inertia<double>(mass, com, moments.asDiagonal()));
        return l;
    }

    Joint<double> joint(const std::string &name, JointType type, const std::string &parent, const std::string &child, const Eigen::Vector3d &axis,
                        const Eigen::Vector3d &offset, double turn)
    {
        Joint<double> j(name, type);
        j.setParentLink(parent);
        j.setChildLink(child);
        j.setAxis(axis);
        j.setFrame(Motor<double>(Translator<double>(offset),
                                 Rotor<double>(Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d(1, 2, 3).normalized())))));
        if (type == JointType::revolute)
        {
            j.setLimits(JointLimits<double>{ -2.5, 2.5, 2.0, 50.0 });
        }
        else if (type == JointType::prismatic)
        {
            j.setLimits(JointLimits<double>{ -0.4, 0.4, 1.0, 100.0 });
        }
        return j;
    }

    /// A tree of every kind of joint: oblique and coordinate revolute axes, a continuous joint, prismatic joints along
    /// an oblique and a coordinate axis, two branches from one body, a fixed joint carrying mass, and (`follower`) a
    /// joint that follows another on the other branch with multiplier -0.7 and offset 0.2.
    System<double> handMadeTree(bool follower)
    {
        System<double> s(follower ? "tree_with_follower" : "tree");
        s.addLink(body("base", 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
        s.addLink(body("l1", 3.0, Eigen::Vector3d(0.1, -0.05, 0.2), Eigen::Vector3d(0.05, 0.06, 0.04)));
        s.addLink(body("l2", 2.0, Eigen::Vector3d(0.0, 0.15, 0.05), Eigen::Vector3d(0.02, 0.03, 0.04)));
        s.addLink(body("l3", 1.0, Eigen::Vector3d(0.2, 0.0, -0.1), Eigen::Vector3d(0.01, 0.012, 0.015)));
        s.addLink(body("tool", 0.5, Eigen::Vector3d(0.0, 0.05, 0.05), Eigen::Vector3d(0.002, 0.002, 0.003)));
        s.addLink(body("l4", 1.5, Eigen::Vector3d(-0.1, 0.1, 0.0), Eigen::Vector3d(0.02, 0.02, 0.03)));
        s.addLink(body("l5", 0.8, Eigen::Vector3d(0.05, 0.05, 0.1), Eigen::Vector3d(0.01, 0.01, 0.01)));
        s.addLink(body("l6", 0.4, Eigen::Vector3d(0.0, 0.0, 0.05), Eigen::Vector3d(0.002, 0.003, 0.004)));
        s.addJoint(joint("j1", JointType::revolute, "base", "l1", Eigen::Vector3d(0.3, -0.5, 0.8), Eigen::Vector3d(0.0, 0.0, 0.3), 0.4));
        s.addJoint(joint("j2", JointType::prismatic, "l1", "l2", Eigen::Vector3d(1.0, 0.0, 1.0), Eigen::Vector3d(0.2, 0.0, 0.3), -0.7));
        s.addJoint(joint("j3", JointType::continuous, "l2", "l3", Eigen::Vector3d::UnitX(), Eigen::Vector3d(0.0, 0.3, 0.1), 1.1));
        s.addJoint(joint("tool_joint", JointType::fixed, "l3", "tool", Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.4, 0.0, 0.0), 0.3));
        s.addJoint(joint("j4", JointType::revolute, "l1", "l4", Eigen::Vector3d::UnitY(), Eigen::Vector3d(-0.1, 0.2, 0.2), -0.2));
        Joint<double> j5 = joint("j5", JointType::revolute, "l4", "l5", Eigen::Vector3d(0.0, 1.0, 1.0), Eigen::Vector3d(0.0, 0.3, 0.0), 0.9);
        if (follower)
        {
            j5.setMimic(JointMimic<double>{ "j3", -0.7, 0.2 });
        }
        s.addJoint(j5);
        s.addJoint(joint("j6", JointType::prismatic, "l5", "l6", Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.1, 0.0, 0.2), 0.5));
        s.finalize();
        return s;
    }

    /// The message of the std::invalid_argument that `call` throws, or "no error".
    template <class Call>
    std::string invalidArgument(const Call &call)
    {
        try
        {
            call();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "no error";
    }
}  // namespace

TEST(DynamicsDerivatives, ThePandaManipulatorAgreesWithFiniteAndAutomaticDifferentiation)
{
    checkManipulator(FrankaEmikaRobot<double>(), "Panda (Manipulator<double, 7>)", automatic_states);
}

TEST(DynamicsDerivatives, TheUR5ManipulatorAgreesWithFiniteAndAutomaticDifferentiation)
{
    checkManipulator(UR5<double>(), "UR5 (Manipulator<double, 6>)", automatic_states);
}

TEST(DynamicsDerivatives, EveryRealRobotAgreesWithFiniteAndAutomaticDifferentiation)
{
    // Arms, the Panda with its hand (a prismatic finger followed by the other), the Solo-12 quadruped's tree and the
    // NAO humanoid's (its hands' fingers follow the hand joints).
    unsigned seed = 1;
    for (const char *file : { "franka_panda.urdf", "ur10.urdf", "kuka_iiwa7.urdf", "solo12.urdf", "nao.urdf" })
    {
        const System<double> system = loadSystemFromUrdf<double>(real_directory + file);
        checkRandomStates(system, file, seed++);
    }
}

TEST(DynamicsDerivatives, AHandMadeTreeOfEveryJointKindAgrees)
{
    const System<double> tree = handMadeTree(false), coupled = handMadeTree(true);
    ASSERT_FALSE(tree.hasFollowers());
    ASSERT_TRUE(coupled.hasFollowers());
    ASSERT_EQ(coupled.getDoF(), tree.getDoF() - 1);
    checkRandomStates(tree, "hand-made tree", 21);
    checkRandomStates(coupled, "hand-made tree with a follower", 22);
}

TEST(DynamicsDerivatives, SpecialStatesAgree)
{
    for (const System<double> &system : { loadSystemFromUrdf<double>(real_directory + "franka_panda.urdf"), handMadeTree(false), handMadeTree(true),
                                          static_cast<const System<double> &>(FrankaEmikaRobot<double>()) })
    {
        const System<AutoDiff> automatic = system.cast<AutoDiff>();
        const Eigen::Index n = system.getDoF();
        std::mt19937 rng(5);
        const State random = randomState(system, rng);
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
        Eigen::VectorXd at_pi(n);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            const bool prismatic = system.getJoint(system.getJointNames()[static_cast<std::size_t>(i)]).getType() == JointType::prismatic;
            at_pi(i) = prismatic ? 0.04 : std::numbers::pi;
        }
        const auto state = [&](const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const Eigen::VectorXd &ddq) {
            State s;
            s.q = q;
            s.dq = dq;
            s.ddq = ddq;
            return s;
        };
        State no_gravity = random;
        no_gravity.gravity.setZero();
        State wrenches_only = state(zero, zero, zero);
        wrenches_only.wrenches = random.wrenches;
        const std::pair<std::string, State> cases[] = {
            { "q = 0 at rest", state(zero, zero, zero) },
            { "q = 0 moving", state(zero, random.dq, random.ddq) },
            { "every joint at pi", state(at_pi, random.dq, random.ddq) },
            { "one joint at pi", state(
                                   [&] {
                                       Eigen::VectorXd q = random.q;
                                       q(0) = std::numbers::pi;
                                       return q;
                                   }(),
                                   random.dq, random.ddq) },
            { "at rest", state(random.q, zero, random.ddq) },
            { "at rest without acceleration", state(random.q, zero, zero) },
            { "without gravity", no_gravity },
            { "q = 0 at rest with wrenches", wrenches_only },
            { "a random state with wrenches", random },
        };
        for (const auto &[label, s] : cases)
        {
            checkState(system, &automatic, s, system.getName() + ": " + label);
        }
    }
}

TEST(DynamicsDerivatives, InFloatTheyAreTheDoubleOnesToFloatPrecision)
{
    using Vector7 = Eigen::Matrix<double, 7, 1>;
    using Vector7f = Eigen::Matrix<float, 7, 1>;
    const FrankaEmikaRobot<double> panda;
    const Manipulator<float, 7> single(panda.cast<float>(), panda.getEEJoint());
    const System<double> tree = loadSystemFromUrdf<double>(real_directory + "franka_panda.urdf");
    const System<float> tree_single = tree.cast<float>();
    std::mt19937 rng(17);
    for (int k = 0; k < 50; ++k)
    {
        SCOPED_TRACE("state " + std::to_string(k));
        const Vector7 q = panda.getRandomConfiguration(rng), dq = randomVector(7, rng), ddq = randomVector(7, rng);
        const Vector7 tau = panda.computeJointTorques(q, dq, ddq);
        const Vector7f qf = q.cast<float>(), dqf = dq.cast<float>(), ddqf = ddq.cast<float>(), tauf = tau.cast<float>();
        const double loose = 1e-3 + 2e-6 * condition(panda.getMassMatrix(q));  // float rounding through M^-1
        const auto d = panda.computeJointTorquesDerivatives(q, dq, ddq);
        const auto f = single.computeJointTorquesDerivatives(qf, dqf, ddqf);
        EXPECT_TRUE(agrees(f.dq.cast<double>(), d.dq, 1e-3, 1)) << "d tau / dq";
        EXPECT_TRUE(agrees(f.dv.cast<double>(), d.dv, 1e-3, 1)) << "d tau / d dq";
        const auto a = panda.computeJointAccelerationsDerivatives(q, dq, tau);
        const auto af = single.computeJointAccelerationsDerivatives(qf, dqf, tauf);
        EXPECT_TRUE(agrees(af.dq.cast<double>(), a.dq, loose, 1)) << "d ddq / dq";
        EXPECT_TRUE(agrees(af.dv.cast<double>(), a.dv, loose, 1)) << "d ddq / d dq";
        EXPECT_TRUE(agrees(single.computeMinverse(qf).cast<double>(), panda.computeMinverse(q), loose, 1)) << "M^-1";
        // The system with the hand: followers and a prismatic finger.
        const State s = randomState(tree, rng);
        const Eigen::VectorXf sq = s.q.cast<float>(), sdq = s.dq.cast<float>(), sddq = s.ddq.cast<float>();
        const double tree_loose = 1e-3 + 2e-6 * condition(tree.getMassMatrix(s.q));
        const auto dt = tree.computeJointTorquesDerivatives(s.q, s.dq, s.ddq);
        const auto ft = tree_single.computeJointTorquesDerivatives(sq, sdq, sddq);
        EXPECT_TRUE(agrees(ft.dq.cast<double>(), dt.dq, 1e-3, 1)) << "tree: d tau / dq";
        EXPECT_TRUE(agrees(ft.dv.cast<double>(), dt.dv, 1e-3, 1)) << "tree: d tau / d dq";
        EXPECT_TRUE(agrees(tree_single.computeMinverse(sq).cast<double>(), tree.computeMinverse(s.q), tree_loose, 1)) << "tree: M^-1";
    }
}

TEST(DynamicsDerivatives, ArgumentsOfTheWrongSizeAreErrorsNamingBothSizes)
{
    const System<double> panda = loadSystemFromUrdf<double>(real_directory + "franka_panda.urdf");
    ASSERT_EQ(panda.getDoF(), 8);
    const Eigen::VectorXd right = Eigen::VectorXd::Zero(8), short_one = Eigen::VectorXd::Zero(7), long_one = Eigen::VectorXd::Zero(9);
    const auto expectMessage = [](const std::string &message, const std::string &expected) {
        EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message << "\nexpected to contain: " << expected;
    };
    expectMessage(invalidArgument([&] { (void)panda.computeJointTorquesDerivatives(short_one, right, right); }),
                  "System::computeJointTorquesDerivatives: q has size 7, expected 8");
    expectMessage(invalidArgument([&] { (void)panda.computeJointTorquesDerivatives(right, long_one, right); }),
                  "System::computeJointTorquesDerivatives: dq has size 9, expected 8");
    expectMessage(invalidArgument([&] { (void)panda.computeJointTorquesDerivatives(right, right, short_one); }),
                  "System::computeJointTorquesDerivatives: ddq has size 7, expected 8");
    expectMessage(invalidArgument([&] { (void)panda.computeJointAccelerationsDerivatives(long_one, right, right); }),
                  "System::computeJointAccelerationsDerivatives: q has size 9, expected 8");
    expectMessage(invalidArgument([&] { (void)panda.computeJointAccelerationsDerivatives(right, short_one, right); }),
                  "System::computeJointAccelerationsDerivatives: dq has size 7, expected 8");
    expectMessage(invalidArgument([&] { (void)panda.computeJointAccelerationsDerivatives(right, right, long_one); }),
                  "System::computeJointAccelerationsDerivatives: tau has size 9, expected 8");
    expectMessage(invalidArgument([&] { (void)panda.computeMinverse(short_one); }), "System::computeMinverse: q has size 7, expected 8");
    // A manipulator of run-time size checks through System, against its chain's 7 joints.
    const Manipulator<double, Eigen::Dynamic> arm(holdingJointsOffChain(panda, "panda_hand_tcp_joint"), "panda_hand_tcp_joint");
    const Eigen::VectorXd seven = Eigen::VectorXd::Zero(7);
    expectMessage(invalidArgument([&] { (void)arm.computeJointTorquesDerivatives(seven, right, seven); }),
                  "System::computeJointTorquesDerivatives: dq has size 8, expected 7");
    expectMessage(invalidArgument([&] { (void)arm.computeMinverse(right); }), "System::computeMinverse: q has size 8, expected 7");
    EXPECT_EQ(invalidArgument([&] { (void)arm.computeJointAccelerationsDerivatives(seven, seven, seven); }), "no error");
}

TEST(DynamicsDerivatives, ASingularMassMatrixIsForwardDynamicsError)
{
    // The second link has no inertia: joint 'wrist' moves nothing, and M is singular.
    System<double> s("kinematic");
    s.addLink(body("base", 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
    s.addLink(body("upper", 1.0, Eigen::Vector3d(0.3, 0.0, 0.0), Eigen::Vector3d(0.01, 0.01, 0.01)));
    s.addLink(body("lower", 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
    s.addJoint(joint("shoulder", JointType::revolute, "base", "upper", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0.0));
    s.addJoint(joint("wrist", JointType::revolute, "upper", "lower", Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.5, 0.0, 0.0), 0.0));
    s.finalize();
    const Manipulator<double, 2> arm(s, "wrist");
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    const auto singularJoint = [](const auto &call) -> std::string {
        try
        {
            call();
        }
        catch (const SingularMassMatrixError &e)
        {
            return e.joint();
        }
        return "no error";
    };
    EXPECT_EQ(singularJoint([&] { (void)arm.computeMinverse(zero); }), "wrist");
    EXPECT_EQ(singularJoint([&] { (void)arm.computeJointAccelerationsDerivatives(zero, zero, zero); }), "wrist");
    EXPECT_EQ(singularJoint([&] { (void)s.computeMinverse(Eigen::VectorXd(zero)); }), "wrist");
    EXPECT_EQ(
      singularJoint([&] { (void)s.computeJointAccelerationsDerivatives(Eigen::VectorXd(zero), Eigen::VectorXd(zero), Eigen::VectorXd(zero)); }),
      "wrist");
    EXPECT_EQ(singularJoint([&] { (void)s.computeJointAccelerations(Eigen::VectorXd(zero), Eigen::VectorXd(zero), Eigen::VectorXd(zero)); }),
              "wrist");
    // The torque derivatives need no inverse: they exist.
    const auto d = arm.computeJointTorquesDerivatives(zero, zero, zero);
    EXPECT_TRUE(d.dq.allFinite() && d.dv.allFinite());
}
