#include <algorithm>
#include <cmath>
#include <gafro/algebra/cga/Motor.hxx>
#include <gafro/optimization.hpp>
#include <gafro/robot/KinematicChain.hpp>
#include <gafro/robot/Manipulator.hxx>
#include <gafro/robot/System.hxx>
#include <gafro_ros/inverse_kinematics_solver.hpp>
#include <gafro_ros/reach_request.hpp>
#include <optional>
#include <set>

namespace gafro_ros
{
    const char *statusName(gafro::InverseKinematicsStatus status)
    {
        switch (status)
        {
            case gafro::InverseKinematicsStatus::converged:
                return "converged";
            case gafro::InverseKinematicsStatus::iteration_limit:
                return "iteration_limit";
            case gafro::InverseKinematicsStatus::stalled:
                return "stalled";
            case gafro::InverseKinematicsStatus::invalid_input:
                return "invalid_input";
        }
        return "invalid_input";
    }

    namespace
    {
        InverseKinematicsSolution toSolution(const gafro::InverseKinematicsResult<double, Eigen::Dynamic> &result)
        {
            InverseKinematicsSolution solution;
            solution.status = statusName(result.status);
            solution.q = result.q;
            solution.residual = result.residual;
            solution.iterations = result.iterations;
            return solution;
        }

        /// Throws std::invalid_argument listing the joints when the system has no joint `joint`.
        void requireJoint(const gafro::System<double> &system, const std::string &joint)
        {
            if (!system.hasJoint(joint))
            {
                std::string names;
                for (const auto &j : system.getJoints())
                {
                    names += (names.empty() ? "'" : ", '") + j.getName() + "'";
                }
                throw std::invalid_argument("end-effector joint '" + joint + "': the robot has no such joint (its joints: " + names + ")");
            }
        }

        /// The system with every moving joint off the chain to `joint` fixed (gafro::holdingJointsOffChain); their
        /// names and positions are appended to `held`.
        gafro::System<double> holdingOffChainJoints(const gafro::System<double> &system, const std::string &joint, std::vector<std::string> &held,
                                                    std::vector<double> &positions)
        {
            std::vector<std::pair<std::string, double>> fixed;
            gafro::System<double> out = gafro::holdingJointsOffChain(system, joint, &fixed);
            for (const auto &[name, position] : fixed)
            {
                held.push_back(name);
                positions.push_back(position);
            }
            return out;
        }

    }  // namespace

    ManipulatorSolver::ManipulatorSolver(const gafro::System<double> &system, const std::string &end_effector_joint)
      : manipulator_((requireJoint(system, end_effector_joint), holdingOffChainJoints(system, end_effector_joint, held_, held_positions_)),
                     end_effector_joint),
        joint_names_(manipulator_.getJointNames()), root_(system.getRootLink()), ee_joint_(end_effector_joint),
        ee_link_(system.getJoint(end_effector_joint).getChildLink()), lower_(manipulator_.getJointLimitsMin()), upper_(manipulator_.getJointLimitsMax())
    {}

    const gafro::Manipulator<double, Eigen::Dynamic> &ManipulatorSolver::manipulator() const
    {
        return manipulator_;
    }

    int ManipulatorSolver::getDoF() const
    {
        return static_cast<int>(joint_names_.size());
    }

    const std::vector<std::string> &ManipulatorSolver::getJointNames() const
    {
        return joint_names_;
    }

    const std::string &ManipulatorSolver::getRootLink() const
    {
        return root_;
    }

    const std::string &ManipulatorSolver::getEEJoint() const
    {
        return ee_joint_;
    }

    const std::string &ManipulatorSolver::getEELink() const
    {
        return ee_link_;
    }

    const std::vector<std::string> &ManipulatorSolver::getHeldJoints() const
    {
        return held_;
    }

    const std::vector<double> &ManipulatorSolver::getHeldPositions() const
    {
        return held_positions_;
    }

    const Eigen::VectorXd &ManipulatorSolver::getJointLimitsMin() const
    {
        return lower_;
    }

    const Eigen::VectorXd &ManipulatorSolver::getJointLimitsMax() const
    {
        return upper_;
    }

    Eigen::VectorXd ManipulatorSolver::clampToLimits(const Eigen::VectorXd &q) const
    {
        return q.cwiseMax(lower_).cwiseMin(upper_);
    }

    Eigen::VectorXd ManipulatorSolver::getNeutralConfiguration() const
    {
        Eigen::VectorXd q(getDoF());
        for (int i = 0; i < getDoF(); ++i)
        {
            q(i) = std::isfinite(lower_(i)) && std::isfinite(upper_(i)) ? 0.5 * (lower_(i) + upper_(i)) : 0.0;
        }
        return q;
    }

    gafro::Motor<double> ManipulatorSolver::getEEMotor(const Eigen::VectorXd &q) const
    {
        return manipulator_.getEEMotor(q);
    }

    InverseKinematicsSolution ManipulatorSolver::solve(const gafro::Motor<double> &target, const Eigen::VectorXd &seed,
                                                       const gafro::InverseKinematicsOptions<double> &options) const
    {
        return toSolution(gafro::solveInverseKinematics(manipulator_, target, clampToLimits(seed), options));
    }

    InverseKinematicsSolution ManipulatorSolver::solve(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &seed,
                                                       const gafro::InverseKinematicsOptions<double> &options) const
    {
        checkReachable(tool, target);
        const Eigen::VectorXd q0 = clampToLimits(seed);
        return std::visit(
          [&](const auto &t, const auto &x) {
              using Tool = std::decay_t<decltype(t)>;
              using Target = std::decay_t<decltype(x)>;
              if constexpr (gafro::detail::TargetResidual<double, Tool, Target>::size() > 0)
              {
                  const gafro::SingleManipulatorTarget<double, Eigen::Dynamic, Tool, Target> cost(manipulator_, t, x);
                  return toSolution(gafro::solveInverseKinematics(manipulator_, cost, q0, options));
              }
              else
              {
                  return InverseKinematicsSolution{};  // unreachable: refused above
              }
          },
          tool, target);
    }

    std::string ManipulatorSolver::onlyLeafJoint(const gafro::System<double> &system)
    {
        std::set<std::string> parents;
        for (const auto &j : system.getJoints())
        {
            parents.insert(j.getParentLink());
        }
        std::vector<std::string> leaves;
        for (const auto &j : system.getJoints())
        {
            if (parents.count(j.getChildLink()) == 0)
            {
                leaves.push_back(j.getName());
            }
        }
        if (leaves.size() == 1)
        {
            return leaves.front();
        }
        std::string names;
        for (const auto &l : leaves)
        {
            names += (names.empty() ? "'" : ", '") + l + "'";
        }
        throw std::invalid_argument("the robot has " + std::to_string(leaves.size()) + " leaf joints (" + names +
                                    "): name the end-effector joint");
    }

}  // namespace gafro_ros
