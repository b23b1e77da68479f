// The one translation unit of the optimal-control templates: the task of every tool/target pair, and
// ManipulatorShootingProblem, BoxFddp and ModelPredictiveControl on Manipulator<double, N>, for each number of joints
// in JointCounts. Nothing else includes them, so that they are compiled once.
#include <gafro/gafro.hpp>
#include <gafro/optimization.hpp>
#include <gafro_ros/optimal_control.hpp>
#include <gafro_ros/reach_request.hpp>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

namespace gafro_ros
{
    namespace
    {
        /// The numbers of joints of the chains the fixed-size model is compiled for: the one place to add one (6 for a
        /// six-joint arm), each of which compiles the solvers once more.
        using JointCounts = std::integer_sequence<int, 7>;

        template <class Tool, class Target>
        constexpr bool reachable = gafro::detail::TargetResidual<double, Tool, Target>::size() > 0;

        /// A list of types, from which the variant of the supported pairs' costs is made.
        template <class... Types>
        struct TypeList
        {};

        /// The list with gafro::SingleManipulatorTarget<double, N, Tool, Target> appended when the pair is supported.
        template <class List, int N, class Tool, class Target, bool = reachable<Tool, Target>>
        struct AppendPair
        {
            using type = List;
        };

        template <int N, class Tool, class Target, class... Costs>
        struct AppendPair<TypeList<Costs...>, N, Tool, Target, true>
        {
            using type = TypeList<Costs..., gafro::SingleManipulatorTarget<double, N, Tool, Target>>;
        };

        /// AppendPair of the tool with each target in turn.
        template <class List, int N, class Tool, class... Targets>
        struct AppendTool
        {
            using type = List;
        };

        template <class List, int N, class Tool, class Target, class... Targets>
        struct AppendTool<List, N, Tool, Target, Targets...> : AppendTool<typename AppendPair<List, N, Tool, Target>::type, N, Tool, Targets...>
        {};

        template <class List, int N, class Tool, class TargetList>
        struct AppendToolOnto;

        template <class List, int N, class Tool, class... Targets>
        struct AppendToolOnto<List, N, Tool, TypeList<Targets...>> : AppendTool<List, N, Tool, Targets...>
        {};

        /// AppendTool of each tool in turn onto the targets of TargetList.
        template <class List, int N, class TargetList, class... Tools>
        struct AppendTools
        {
            using type = List;
        };

        template <class List, int N, class TargetList, class Tool, class... Tools>
        struct AppendTools<List, N, TargetList, Tool, Tools...>
          : AppendTools<typename AppendToolOnto<List, N, Tool, TargetList>::type, N, TargetList, Tools...>
        {};

        template <class List>
        struct VariantOf;

        template <class... Types>
        struct VariantOf<TypeList<Types...>>
        {
            using type = std::variant<Types...>;
        };

        /// std::variant of the costs of every supported pair of a variant's alternatives, tools and targets alike.
        template <int N, class Variant>
        struct PairCostsOf;

        template <int N, class... Kinds>
        struct PairCostsOf<N, std::variant<Kinds...>>
        {
            using type = typename VariantOf<typename AppendTools<TypeList<>, N, TypeList<Kinds...>, Kinds...>::type>::type;
        };

        /// The cost of each tool/target pair of Primitive that gafro::SingleManipulatorTarget supports: nothing to keep
        /// in step with its table by hand.
        template <int N>
        using PairCosts = typename PairCostsOf<N, Primitive>::type;

        /// The task of a tool/target pair chosen at run time, for ManipulatorShootingProblem and the inverse kinematics
        /// of its warm start: the pair's gafro::SingleManipulatorTarget, its residual of the pair's size in a vector of
        /// fixed capacity (no allocation). The manipulator must outlive the task.
        template <int N>
        class ReachingTask
        {
          public:
            static constexpr int max_residual_size = 6;
            using Vector = Eigen::Matrix<double, N, 1>;
            using Residual = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, max_residual_size, 1>;
            using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, N, Eigen::ColMajor, max_residual_size, N>;

            /// Throws std::invalid_argument for a pair checkReachable refuses.
            ReachingTask(const gafro::Manipulator<double, N> &manipulator, const Primitive &tool, const Primitive &target)
              : cost_(makeCost(manipulator, tool, target))
            {}

            [[nodiscard]] Residual getError(const Vector &q) const
            {
                Residual error;
                std::visit([&](const auto &cost) { error = cost.getError(q); }, cost_);
                return error;
            }

            void getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const
            {
                std::visit(
                  [&](const auto &cost) {
                      using Cost = std::decay_t<decltype(cost)>;
                      typename Cost::Residual r;
                      typename Cost::Jacobian j;
                      cost.getErrorAndJacobian(q, r, j);
                      error = r;
                      jacobian = j;
                  },
                  cost_);
            }

          private:
            static PairCosts<N> makeCost(const gafro::Manipulator<double, N> &manipulator, const Primitive &tool, const Primitive &target)
            {
                checkReachable(tool, target);
                return std::visit(
                  [&manipulator](const auto &t, const auto &x) -> PairCosts<N> {
                      using Tool = std::decay_t<decltype(t)>;
                      using Target = std::decay_t<decltype(x)>;
                      if constexpr (reachable<Tool, Target>)
                      {
                          return gafro::SingleManipulatorTarget<double, N, Tool, Target>(manipulator, t, x);
                      }
                      else
                      {
                          throw std::logic_error("ReachingTask: a pair that checkReachable accepts has no cost");
                      }
                  },
                  tool, target);
            }

            PairCosts<N> cost_;
        };

        const char *optimalControlStatusName(gafro::OptimalControlStatus status)
        {
            switch (status)
            {
                case gafro::OptimalControlStatus::converged:
                    return "converged";
                case gafro::OptimalControlStatus::iteration_limit:
                    return "iteration_limit";
                case gafro::OptimalControlStatus::stalled:
                    return "stalled";
                case gafro::OptimalControlStatus::invalid_input:
                    return "invalid_input";
            }
            return "invalid_input";
        }

        /// The chain as a gafro::Manipulator<double, N>, its planner and its controller.
        template <int N>
        class FixedChain
        {
          public:
            using Vector = Eigen::Matrix<double, N, 1>;
            using State = Eigen::Matrix<double, 2 * N, 1>;
            using Task = ReachingTask<N>;
            using Problem = gafro::ManipulatorShootingProblem<double, N, Task>;
            using Controller = gafro::ModelPredictiveControl<double, N, Task>;

            FixedChain(const gafro::System<double> &system, const std::string &end_effector_joint) : manipulator_(system, end_effector_joint)
            {}

            [[nodiscard]] const std::vector<std::string> &getJointNames() const
            {
                return manipulator_.getJointNames();
            }

            [[nodiscard]] ReachingMotion plan(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q0, const Eigen::VectorXd &v0,
                                              const ReachingMotionOptions &options) const;
            TrackingTick track(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q, const Eigen::VectorXd &v,
                               const Eigen::VectorXd &posture, const TrackingOptions &options);

            void resetTracking()
            {
                controller_.reset();
            }

            void simulate(Eigen::VectorXd &q, Eigen::VectorXd &v, const Eigen::VectorXd &u, double dt) const;

          private:
            /// (q, v); std::invalid_argument when either has not N entries or is not finite.
            static State stateOf(const Eigen::VectorXd &q, const Eigen::VectorXd &v);
            static ReachingMotion motionOf(const Problem &problem, const gafro::BoxFddpResult<double, N> &result);

            gafro::Manipulator<double, N> manipulator_;
            /// Made by the first track(); its problem keeps a reference to manipulator_.
            std::optional<Controller> controller_;
        };

        template <int N>
        auto FixedChain<N>::stateOf(const Eigen::VectorXd &q, const Eigen::VectorXd &v) -> State
        {
            if (q.size() != N || v.size() != N)
            {
                throw std::invalid_argument("a state of " + std::to_string(q.size()) + " positions and " + std::to_string(v.size()) +
                                            " velocities for a chain of " + std::to_string(N) + " joints");
            }
            if (!q.allFinite() || !v.allFinite())
            {
                throw std::invalid_argument("a state that is not finite");
            }
            State x;
            x << q, v;
            return x;
        }

        template <int N>
        ReachingMotion FixedChain<N>::plan(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q0, const Eigen::VectorXd &v0,
                                           const ReachingMotionOptions &options) const
        {
            if (options.max_iterations < 1)
            {
                throw std::invalid_argument("max_iterations must be at least 1, got " + std::to_string(options.max_iterations));
            }
            gafro::ShootingProblemOptions<double> problem_options;
            problem_options.nodes = options.nodes;
            problem_options.dt = options.dt;
            const State x0 = stateOf(q0, v0);
            Problem problem(manipulator_, Task(manipulator_, tool, target), x0, problem_options);
            // The posture the redundancy keeps: the start at rest (a moving start's velocity is no reference).
            State reference = x0;
            reference.template tail<N>().setZero();
            problem.setReferenceState(reference);
            gafro::BoxFddpOptions<double> solver_options;
            solver_options.max_iterations = options.max_iterations;
            gafro::BoxFddp<double, N, Task> solver(solver_options);
            return motionOf(problem, solver.solve(problem));
        }

        template <int N>
        ReachingMotion FixedChain<N>::motionOf(const Problem &problem, const gafro::BoxFddpResult<double, N> &result)
        {
            ReachingMotion motion;
            motion.status = optimalControlStatusName(result.status);
            motion.iterations = result.iterations;
            const int nodes = problem.nodes();
            const std::size_t states = static_cast<std::size_t>(nodes) + 1;
            if (result.status == gafro::OptimalControlStatus::invalid_input || result.xs.size() != states || result.us.size() + 1 != states)
            {
                return motion;
            }
            motion.feasible = result.feasible;
            motion.cost = result.cost;
            motion.positions.resize(N, nodes + 1);
            motion.velocities.resize(N, nodes + 1);
            motion.accelerations.resize(N, nodes);
            motion.torques.resize(N, nodes);
            for (int k = 0; k <= nodes; ++k)
            {
                const State &x = result.xs[static_cast<std::size_t>(k)];
                motion.positions.col(k) = x.template head<N>();
                motion.velocities.col(k) = x.template tail<N>();
            }
            for (int k = 0; k < nodes; ++k)
            {
                motion.torques.col(k) = result.us[static_cast<std::size_t>(k)];
                motion.accelerations.col(k) = (motion.velocities.col(k + 1) - motion.velocities.col(k)) / problem.dt();
            }
            motion.residual = problem.taskResidual(result.xs.back());
            return motion;
        }

        template <int N>
        TrackingTick FixedChain<N>::track(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q, const Eigen::VectorXd &v,
                                          const Eigen::VectorXd &posture, const TrackingOptions &options)
        {
            const Task task(manipulator_, tool, target);
            const State x = stateOf(q, v);
            if (!controller_)
            {
                gafro::ShootingProblemOptions<double> problem_options;
                problem_options.nodes = options.nodes;
                problem_options.dt = options.dt;
                gafro::ModelPredictiveControlOptions<double> controller_options;
                controller_options.iterations_per_tick = options.iterations_per_tick;
                controller_options.first_tick_iterations = options.first_tick_iterations;
                const Eigen::VectorXd rest = Eigen::VectorXd::Zero(N);
                controller_.emplace(manipulator_, task, stateOf(posture, rest), problem_options, controller_options);
            }
            const Vector u = controller_->step(x, task);
            const gafro::BoxFddpResult<double, N> &result = controller_->getLastResult();
            TrackingTick tick;
            tick.status = optimalControlStatusName(result.status);
            tick.iterations = result.iterations;
            tick.residual = controller_->getProblem().taskResidual(x);
            if (result.status == gafro::OptimalControlStatus::invalid_input || result.us.empty() || result.xs.size() != result.us.size() + 1)
            {
                tick.torques = u;
                return tick;
            }
            tick.torques.resize(N, static_cast<Eigen::Index>(result.us.size()));
            tick.positions.resize(N, static_cast<Eigen::Index>(result.xs.size()));
            for (std::size_t k = 0; k < result.us.size(); ++k)
            {
                tick.torques.col(static_cast<Eigen::Index>(k)) = result.us[k];
            }
            for (std::size_t k = 0; k < result.xs.size(); ++k)
            {
                tick.positions.col(static_cast<Eigen::Index>(k)) = result.xs[k].template head<N>();
            }
            return tick;
        }

        template <int N>
        void FixedChain<N>::simulate(Eigen::VectorXd &q, Eigen::VectorXd &v, const Eigen::VectorXd &u, double dt) const
        {
            if (u.size() != N)
            {
                throw std::invalid_argument("simulate: " + std::to_string(u.size()) + " torques for a chain of " + std::to_string(N) + " joints");
            }
            const State x = stateOf(q, v);
            const Vector torques = u;
            // The plant of gafro::simulateClosedLoop: the same forward dynamics and integrator as the plans, one step.
            const State next = gafro::detail::plantStep<double, N>(manipulator_, x, torques, gafro::ShootingProblemOptions<double>().gravity, dt, 1);
            q = next.template head<N>();
            v = next.template tail<N>();
        }

        template <class Counts>
        struct FixedChains;

        template <int... n>
        struct FixedChains<std::integer_sequence<int, n...>>
        {
            using type = std::variant<FixedChain<n>...>;
        };

        template <int... n>
        std::string jointCountsText(std::integer_sequence<int, n...>)
        {
            std::string text;
            ((text += (text.empty() ? "" : ", ") + std::to_string(n)), ...);
            return text;
        }
    }  // namespace

    namespace detail
    {
        /// The chain as the FixedChain of its number of joints.
        struct OptimalControlModel
        {
            FixedChains<JointCounts>::type chain;

            template <int N>
            OptimalControlModel(std::in_place_type_t<FixedChain<N>> kind, const gafro::System<double> &system, const std::string &end_effector_joint)
              : chain(kind, system, end_effector_joint)
            {}
        };
    }  // namespace detail

    namespace
    {
        /// The model of the number of joints dof, or none when it is not one of counts.
        template <int... n>
        std::unique_ptr<detail::OptimalControlModel> makeModel(std::integer_sequence<int, n...>, int dof, const gafro::System<double> &system,
                                                               const std::string &end_effector_joint)
        {
            std::unique_ptr<detail::OptimalControlModel> model;
            ((dof == n ? void(model = std::make_unique<detail::OptimalControlModel>(std::in_place_type<FixedChain<n>>, system, end_effector_joint))
                       : void()),
             ...);
            return model;
        }
    }  // namespace

    ManipulatorOptimalControl::ManipulatorOptimalControl(const gafro::System<double> &system, const std::string &end_effector_joint)
      : chain_(system, end_effector_joint)
    {
        // The chain's system, its joints off the chain held as ManipulatorSolver holds them.
        const gafro::System<double> held(chain_.manipulator());
        model_ = makeModel(JointCounts(), chain_.getDoF(), held, end_effector_joint);
        if (!model_)
        {
            throw std::invalid_argument("optimal control: the chain from '" + chain_.getRootLink() + "' to joint '" + end_effector_joint + "' has " +
                                        std::to_string(chain_.getDoF()) + " moving joints, and the fixed-size dynamics are compiled for chains of " +
                                        supportedJointCounts() + " joints");
        }
        const bool same_order = std::visit([this](const auto &fixed) { return fixed.getJointNames() == chain_.getJointNames(); }, model_->chain);
        if (!same_order)
        {
            throw std::logic_error("optimal control: the fixed-size chain's joints are not in the order of the chain's");
        }
    }

    ManipulatorOptimalControl::~ManipulatorOptimalControl() = default;

    std::string ManipulatorOptimalControl::supportedJointCounts()
    {
        return jointCountsText(JointCounts());
    }

    const ManipulatorSolver &ManipulatorOptimalControl::chain() const
    {
        return chain_;
    }

    int ManipulatorOptimalControl::getDoF() const
    {
        return chain_.getDoF();
    }

    const std::vector<std::string> &ManipulatorOptimalControl::getJointNames() const
    {
        return chain_.getJointNames();
    }

    ReachingMotion ManipulatorOptimalControl::plan(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q0,
                                                   const Eigen::VectorXd &v0, const ReachingMotionOptions &options) const
    {
        return std::visit([&](const auto &fixed) { return fixed.plan(tool, target, q0, v0, options); }, model_->chain);
    }

    TrackingTick ManipulatorOptimalControl::track(const Primitive &tool, const Primitive &target, const Eigen::VectorXd &q, const Eigen::VectorXd &v,
                                                  const Eigen::VectorXd &posture, const TrackingOptions &options)
    {
        return std::visit([&](auto &fixed) { return fixed.track(tool, target, q, v, posture, options); }, model_->chain);
    }

    void ManipulatorOptimalControl::resetTracking()
    {
        std::visit([](auto &fixed) { fixed.resetTracking(); }, model_->chain);
    }

    void ManipulatorOptimalControl::simulate(Eigen::VectorXd &q, Eigen::VectorXd &v, const Eigen::VectorXd &u, double dt) const
    {
        std::visit([&](const auto &fixed) { fixed.simulate(q, v, u, dt); }, model_->chain);
    }

}  // namespace gafro_ros
