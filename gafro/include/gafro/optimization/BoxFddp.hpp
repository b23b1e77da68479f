// Control-limited, feasibility-driven differential dynamic programming (box-FDDP) for ManipulatorShootingProblem.
#pragma once

#include <Eigen/Cholesky>
#include <chrono>
#include <gafro/optimization/ManipulatorShootingProblem.hpp>
#include <limits>
#include <vector>

namespace gafro
{
    enum class OptimalControlStatus
    {
        converged,        ///< feasible (every gap closed) and the expected decrease of a full step within the tolerance
        iteration_limit,  ///< max_iterations reached before that
        stalled,          ///< no step was accepted with the regularisation at its largest
        invalid_input     ///< a warm start of the wrong length, or an initial state, warm start or cost that is not finite
    };

    const char *toString(OptimalControlStatus status);

    /// The parameters of BoxFddp; the defaults are meant to be used as they are.
    template <class T>
    struct BoxFddpOptions
    {
        int max_iterations = 50;
        /// Convergence: the trajectory is feasible and a full step is expected to lower the cost by at most this much.
        T tolerance = T(1e-7);
        /// A trajectory is feasible when no coefficient of a gap f(x_k, u_k) - x_{k+1} exceeds this.
        T feasibility_tolerance = T(1e-9);
        /// The regularisation mu added to the diagonal of Q_uu: it starts at initial_regularisation, is multiplied by
        /// regularisation_factor when a backward pass fails (Q_uu not positive definite) or no step is accepted, and
        /// divided by it after a full step, within [min_regularisation, max_regularisation] (beyond: stalled).
        T initial_regularisation = T(1e-9);
        T min_regularisation = T(1e-9);
        T max_regularisation = T(1e9);
        T regularisation_factor = T(10);
        /// The line search tries the steps 1, step_reduction, step_reduction^2, ... (line_search_steps of them). A step
        /// is accepted when the cost falls by at least armijo times the decrease the quadratic model expects; while the
        /// trajectory has gaps and the model expects the cost to rise (closing the gaps costs), when it rises by at most
        /// infeasible_increase times that.
        T armijo = T(0.1);
        T infeasible_increase = T(2);
        T step_reduction = T(0.5);
        int line_search_steps = 10;
        /// Projected-Newton iterations of the box QP of each node.
        int box_qp_iterations = 30;
    };

    /// The wall-clock time of each phase of a solve (seconds, summed over its iterations) and how often each ran.
    struct OptimalControlTimings
    {
        double calc = 0.0;           ///< the costs and gaps of the warm start
        double calc_diff = 0.0;      ///< the integrator's Jacobians and the costs' derivatives at every node
        double backward_pass = 0.0;  ///< the Riccati recursion with the box QPs (retries included), and the model of the step
        double forward_pass = 0.0;   ///< the rollouts of the line search, with their costs
        int calc_diff_count = 0;
        int backward_pass_count = 0;
        int rollout_count = 0;
    };

    template <class T, int N>
    struct BoxFddpResult
    {
        using State = Eigen::Matrix<T, 2 * N, 1>;
        using Vector = Eigen::Matrix<T, N, 1>;

        OptimalControlStatus status = OptimalControlStatus::invalid_input;
        int iterations = 0;
        /// The cost of the warm start, then after each iteration (iterations + 1 entries unless the input was invalid).
        std::vector<T> costs;
        /// States (nodes + 1, xs[0] the initial state) and controls (nodes, within the effort limits).
        std::vector<State> xs;
        std::vector<Vector> us;
        T cost = std::numeric_limits<T>::infinity();
        /// The largest coefficient of the gaps f(x_k, u_k) - x_{k+1}: 0 once a full step was taken.
        T gap = std::numeric_limits<T>::infinity();
        bool feasible = false;
        /// The decrease a full step of the last backward pass expected (to first order).
        T expected_decrease = T(0);
        T regularisation = T(0);
        OptimalControlTimings timings;

        [[nodiscard]] bool converged() const
        {
            return status == OptimalControlStatus::converged;
        }
    };

    namespace detail
    {
        /// The solution of a box QP and the factor the feedback gains are solved with.
        template <class T, int N>
        struct BoxQp
        {
            Eigen::Matrix<T, N, 1> x = Eigen::Matrix<T, N, 1>::Zero();
            /// The controls not held at a bound (clamped: at a bound with the gradient pointing out of the box).
            Eigen::Matrix<bool, N, 1> free = Eigen::Matrix<bool, N, 1>::Constant(true);
            /// Cholesky factor of the Hessian with the rows and columns of the clamped controls replaced by the identity's.
            Eigen::LLT<Eigen::Matrix<T, N, N>> factor;
        };

        /// Minimises 0.5 x^T h x + g^T x within lower <= x <= upper by projected Newton steps from qp.x (clamped into the
        /// box): each iteration holds the clamped controls, takes the Newton step of the free ones and projects it on
        /// the box with an Armijo backtracking. On return qp holds x, the free set at x and the factor of h on it; false
        /// when h on the free set is not positive definite. h is factored again only when the free set changes.
        template <class T, int N>
        bool solveBoxQp(const Eigen::Matrix<T, N, N> &h, const Eigen::Matrix<T, N, 1> &g, const Eigen::Matrix<T, N, 1> &lower,
                        const Eigen::Matrix<T, N, 1> &upper, const BoxFddpOptions<T> &options, BoxQp<T, N> &qp);
    }  // namespace detail

    /// Box-FDDP: differential dynamic programming with the controls in a box and gaps allowed between the nodes. Each
    /// iteration linearises the dynamics and takes the Gauss-Newton model of the costs along the trajectory (calcDiff),
    /// runs the Riccati recursion backwards from the terminal node (the value's gradient corrected by each gap) with a
    /// box QP on the controls of each node, whose feedback rows are zero for clamped controls (backward pass), then
    /// rolls the dynamics out with the step alpha k + K dx, closing each gap by the fraction alpha, and accepts the first
    /// alpha of the line search whose cost change agrees with the quadratic model (forward pass). A warm start need not
    /// be feasible: its gaps close as full steps are accepted. The solver keeps its work arrays between solves (one per
    /// thread).
    template <class T, int N, class Task>
    class BoxFddp
    {
      public:
        using Problem = ManipulatorShootingProblem<T, N, Task>;
        using State = typename Problem::State;
        using Vector = typename Problem::Vector;
        using Matrix = typename Problem::Matrix;
        using StateMatrix = typename Problem::StateMatrix;
        using ControlJacobian = typename Problem::ControlJacobian;
        using Derivatives = typename Problem::Derivatives;
        /// A feedback gain: rows of controls, columns of states.
        using Gain = Eigen::Matrix<T, N, 2 * N>;
        using Result = BoxFddpResult<T, N>;

        explicit BoxFddp(const BoxFddpOptions<T> &options = {});

        [[nodiscard]] const BoxFddpOptions<T> &getOptions() const;
        void setOptions(const BoxFddpOptions<T> &options);

        /// Solves from the problem's task warm start (taskWarmStart: inverse kinematics and a quintic towards it).
        Result solve(const Problem &problem);
        /// Solves from the states xs (nodes + 1; xs[0] is replaced by the initial state) and the controls us (nodes,
        /// clamped into the box), which need not be consistent with the dynamics.
        Result solve(const Problem &problem, const std::vector<State> &xs, const std::vector<Vector> &us);

        /// The feedback gains K_k and feedforward steps k_k of the last backward pass.
        [[nodiscard]] const std::vector<Gain> &getFeedbackGains() const;
        [[nodiscard]] const std::vector<Vector> &getFeedforward() const;

      private:
        using Clock = std::chrono::steady_clock;

        /// The quadratic model of a node's action value Q(dx, du): its gradients and Gauss-Newton Hessian blocks.
        struct ActionValue
        {
            State qx;
            Vector qu;
            StateMatrix qxx;
            Matrix quu;
            Gain qux;
        };

        /// Checks and takes the warm start, evaluates it; false (result invalid) for invalid input.
        bool start(const Problem &problem, const std::vector<State> &xs, const std::vector<Vector> &us, Result &result);
        void resize(int nodes);
        /// One iteration: derivatives (when the trajectory changed), backward pass, convergence test, line search.
        void iterate(const Problem &problem, Result &result);
        /// The backward pass, the regularisation raised until it succeeds; false when it passes its largest.
        bool backwardPassRegularised(const Problem &problem, Result &result);
        /// The cost of xs_, us_ and their gaps; infinity when either is not finite.
        T calc(const Problem &problem);
        void calcDiff(const Problem &problem);
        bool backwardPass(const Problem &problem);
        /// The Riccati step of node k; false when its Q_uu is not positive definite on the free controls.
        bool backwardNode(const Problem &problem, int k);
        /// Q of node k from its model and the value of node k + 1, by the blocks of the integrator's Jacobians.
        void actionValue(const Problem &problem, int k, ActionValue &value) const;
        /// g_ and h_: the cost change of the step alpha is expected to be alpha g_ + 0.5 alpha^2 h_ (the linearised
        /// rollout of the full step through the quadratic model).
        void expectedModel(const Problem &problem);
        /// The trial of step alpha into xs_try_, us_try_; its cost (infinity when a state is not finite).
        T forwardPass(const Problem &problem, const T &alpha);
        /// Tries the steps; true when one was accepted (and taken).
        bool lineSearch(const Problem &problem, Result &result);
        [[nodiscard]] bool accepts(const T &cost_try, const T &alpha) const;
        void takeStep(const T &cost_try, const T &alpha);
        [[nodiscard]] T largestGap() const;
        /// Multiplies the regularisation by its factor; false when it passes max_regularisation.
        bool increaseRegularisation();
        void decreaseRegularisation();
        void finish(Result &result) const;

        BoxFddpOptions<T> options_;
        std::vector<State> xs_, xs_try_, gaps_, vx_;
        std::vector<Vector> us_, us_try_, feedforward_;
        std::vector<Gain> gains_;
        std::vector<StateMatrix> vxx_;
        std::vector<Derivatives> derivatives_;
        detail::BoxQp<T, N> qp_;
        T cost_ = T(0), mu_ = T(0), g_ = T(0), h_ = T(0);
        bool feasible_ = false;
        bool derivatives_current_ = false;
    };

    /// Solves the problem with box-FDDP from its rest warm start.
    template <class T, int N, class Task>
    BoxFddpResult<T, N> solveBoxFddp(const ManipulatorShootingProblem<T, N, Task> &problem, const BoxFddpOptions<T> &options = {});

    /// Solves the problem with box-FDDP from a warm start (see BoxFddp::solve).
    template <class T, int N, class Task>
    BoxFddpResult<T, N> solveBoxFddp(const ManipulatorShootingProblem<T, N, Task> &problem,
                                     const std::vector<typename ManipulatorShootingProblem<T, N, Task>::State> &xs,
                                     const std::vector<typename ManipulatorShootingProblem<T, N, Task>::Vector> &us,
                                     const BoxFddpOptions<T> &options = {});

}  // namespace gafro
