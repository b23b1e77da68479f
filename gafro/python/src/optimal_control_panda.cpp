// The optimal control of the fixed-size Franka Emika Panda (ManipulatorImpl<7>): the shooting problem, box-FDDP and model
// predictive control of every tool/target pair of SingleManipulatorTarget, dispatched as the inverse kinematics are.
#include "inverse_kinematics.hxx"
#include "optimal_control.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace gafro_python
{
    namespace
    {
        constexpr int panda_dof = 7;
        using Panda = gafro::Manipulator<double, panda_dof>;
        using PandaState = Eigen::Matrix<double, 2 * panda_dof, 1>;
        template <class Tool, class Target>
        using PandaTask = gafro::SingleManipulatorTarget<double, panda_dof, Tool, Target>;

        /// The fixed-size Panda behind the interface, or nullptr.
        const Panda *pandaOf(const AnyManipulator &manipulator)
        {
            const auto *impl = dynamic_cast<const ManipulatorImpl<panda_dof> *>(&manipulator);
            return impl != nullptr ? &impl->model() : nullptr;
        }

        const Panda &requirePanda(const AnyManipulator &manipulator)
        {
            const Panda *panda = pandaOf(manipulator);
            if (panda == nullptr)
            {
                throw std::invalid_argument("optimal control is compiled for the FrankaEmikaRobot (the fixed-size Panda, 7 joints); got a "
                                            "manipulator of " +
                                            std::to_string(manipulator.dof()) + " joints" +
                                            (manipulator.dof() == 7 ? " of run-time size (gafro.Manipulator)" : ""));
            }
            return *panda;
        }

        PandaState toPandaState(const Eigen::VectorXd &x, const char *argument)
        {
            if (x.size() != 2 * panda_dof)
            {
                throw std::invalid_argument(std::string(argument) + ": expected shape (" + std::to_string(2 * panda_dof) + ",), got shape (" +
                                            std::to_string(x.size()) + ",)");
            }
            return PandaState(x);
        }

        /// The result with run-time sizes; `residual` the task's |r| at its last state.
        template <class Problem>
        OptimalControlSolution solutionOf(const gafro::BoxFddpResult<double, panda_dof> &result, const Problem &problem)
        {
            OptimalControlSolution s;
            s.status = result.status;
            s.iterations = result.iterations;
            s.costs = result.costs;
            s.xs.resize(static_cast<Eigen::Index>(result.xs.size()), 2 * panda_dof);
            for (std::size_t k = 0; k < result.xs.size(); ++k)
            {
                s.xs.row(static_cast<Eigen::Index>(k)) = result.xs[k].transpose();
            }
            s.us.resize(static_cast<Eigen::Index>(result.us.size()), panda_dof);
            for (std::size_t k = 0; k < result.us.size(); ++k)
            {
                s.us.row(static_cast<Eigen::Index>(k)) = result.us[k].transpose();
            }
            s.cost = result.cost;
            s.gap = result.gap;
            s.feasible = result.feasible;
            if (!result.xs.empty())
            {
                s.residual = problem.taskResidual(result.xs.back());
            }
            s.timings = result.timings;
            return s;
        }

        /// ModelPredictiveControl of one pair; the Panda is kept alive by `owner`.
        template <class Tool, class Target>
        class PandaModelPredictiveControl final : public AnyModelPredictiveControl
        {
          public:
            using Task = PandaTask<Tool, Target>;

            PandaModelPredictiveControl(std::shared_ptr<const AnyManipulator> owner, const Panda &panda, const Tool &tool, const Target &target,
                                        const PandaState &x0, const ShootingProblemOptions &problem_options,
                                        const ModelPredictiveControlOptions &options)
              : owner_(std::move(owner)), panda_(&panda), control_(panda, Task(panda, tool, target), x0, problem_options, options)
            {}

            Eigen::VectorXd step(const Eigen::VectorXd &x, const ToolPrimitive &tool, const TargetPrimitive &target) override
            {
                const Tool *a = std::get_if<Tool>(&tool);
                const Target *b = std::get_if<Target>(&target);
                if (a == nullptr || b == nullptr)
                {
                    throw std::invalid_argument("ModelPredictiveControl.step: the task's tool and target must be of the types the controller "
                                                "was made for");
                }
                const PandaState state = toPandaState(x, "x");
                return Eigen::VectorXd(control_.step(state, Task(*panda_, *a, *b)));
            }

            [[nodiscard]] OptimalControlSolution lastResult() const override
            {
                return solutionOf(control_.getLastResult(), control_.getProblem());
            }

            [[nodiscard]] int ticks() const override
            {
                return control_.ticks();
            }

            void reset() override
            {
                control_.reset();
            }

          private:
            std::shared_ptr<const AnyManipulator> owner_;
            const Panda *panda_;
            gafro::ModelPredictiveControl<double, panda_dof, Task> control_;
        };
    }  // namespace

    bool hasOptimalControl(const AnyManipulator &manipulator)
    {
        return pandaOf(manipulator) != nullptr;
    }

    OptimalControlSolution solveOptimalControl(const AnyManipulator &manipulator, const ToolPrimitive &tool, const TargetPrimitive &target,
                                               const Eigen::VectorXd &x0, const ShootingProblemOptions &options,
                                               const gafro::BoxFddpOptions<double> &solver)
    {
        const Panda &panda = requirePanda(manipulator);
        const PandaState start = toPandaState(x0, "x0");
        OptimalControlSolution s;
        detail::visitPair(tool, target, [&](const auto &a, const auto &b) {
            using Task = PandaTask<std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>>;
            const gafro::ManipulatorShootingProblem<double, panda_dof, Task> problem(panda, Task(panda, a, b), start, options);
            s = solutionOf(gafro::solveBoxFddp(problem, solver), problem);
        });
        return s;
    }

    std::unique_ptr<AnyModelPredictiveControl> makeModelPredictiveControl(std::shared_ptr<const AnyManipulator> manipulator,
                                                                          const ToolPrimitive &tool, const TargetPrimitive &target,
                                                                          const Eigen::VectorXd &x0, const ShootingProblemOptions &problem_options,
                                                                          const ModelPredictiveControlOptions &options)
    {
        const Panda &panda = requirePanda(*manipulator);
        const PandaState start = toPandaState(x0, "x0");
        std::unique_ptr<AnyModelPredictiveControl> control;
        detail::visitPair(tool, target, [&](const auto &a, const auto &b) {
            using Control = PandaModelPredictiveControl<std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>>;
            control = std::make_unique<Control>(manipulator, panda, a, b, start, problem_options, options);
        });
        return control;
    }

}  // namespace gafro_python
