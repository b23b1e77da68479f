// Optimal control of a manipulator: the shooting problem of its torque-driven dynamics over a horizon of nodes,
// with the costs of reaching a target and their derivatives.
#pragma once

#include <gafro/robot/Manipulator.hpp>
#include <type_traits>
#include <vector>

namespace gafro
{
    /// The weights of the terms of ManipulatorShootingProblem's cost. Each term is 0.5 w |r|^2 at a node (not multiplied
    /// by the time step). The defaults are meant to be used as they are, chosen for reaching with the Panda from rest
    /// within one second (100 nodes of 0.01 s): gafro/tests/test_optimal_control.cpp requires them to bring the tool
    /// within 1e-4 of random reachable targets of every tool/target pair, within the effort and position limits. The
    /// residual the task keeps at the optimum is the pull of the other terms divided by terminal_task: raise it for a
    /// tighter reach; raise running_task and lower control for tracking (model predictive control).
    template <class T>
    struct ShootingCostWeights
    {
        /// Running nodes: r = u - g(q), the torques beyond gravity compensation (N m). Small: it smooths the torques
        /// without holding the arm back.
        T control = T(1e-4);
        /// Every node: r = q - q_reference (rad, m): the posture the redundancy keeps.
        T state_position = T(1e-3);
        /// Every node: r = v - v_reference (rad/s, m/s).
        T state_velocity = T(1e-3);
        /// Every node: r_i = the distance of joint i beyond the band joint_limit_margin inside its position limits, zero
        /// within the band. Large: the band works as a wall that keeps every joint within its limits.
        T joint_limits = T(1e6);
        /// The width of that band (rad, m); a range narrower than twice the margin is reduced to its middle.
        T joint_limit_margin = T(0.05);
        /// Running nodes: the task residual. Small: the task pulls along the way, the terminal node reaches.
        T running_task = T(1e-1);
        /// The terminal node: the task residual. Large: the reach. Chosen on 40 random reaches of four tool/target pairs
        /// (all within 1e-4, the largest residual 2.6e-6, 8.2 iterations on average): 1e5 and above make the problem
        /// stiff enough that some line-to-point reaches stall at 1e-3 within 50 iterations.
        T terminal_task = T(1e4);
        /// The terminal node: r = v, the arm at rest at the end of the horizon.
        T terminal_velocity = T(10);
    };

    /// The horizon, the time step, gravity and the cost weights of a ManipulatorShootingProblem.
    template <class T>
    struct ShootingProblemOptions
    {
        /// Number of control intervals; the states are nodes + 1 (the last one terminal).
        int nodes = 100;
        /// Time step of the integrator (s).
        T dt = T(0.01);
        /// Gravity in the root frame (m/s^2).
        Eigen::Matrix<T, 3, 1> gravity = Eigen::Matrix<T, 3, 1>(T(0), T(0), T(-9.81));
        ShootingCostWeights<T> weights;
    };

    /// The first-order model of one node: the Jacobians of the integrator and the gradient and Gauss-Newton Hessian of the
    /// node's cost, in the state x = (q, v) and the control u = tau. A terminal node has no control: its fx, fu, lu, luu
    /// and lux are zero. The integrator is semi-implicit Euler (q+ = q + dt v+): the top rows of fx are [I, 0] plus dt
    /// times its bottom rows, those of fu dt times its bottom rows, which BoxFddp's backward pass relies on.
    template <class T, int N>
    struct ShootingNodeDerivatives
    {
        Eigen::Matrix<T, 2 * N, 2 * N> fx;  ///< d x_next / d x
        Eigen::Matrix<T, 2 * N, N> fu;      ///< d x_next / d u
        Eigen::Matrix<T, 2 * N, 1> lx;
        Eigen::Matrix<T, N, 1> lu;
        Eigen::Matrix<T, 2 * N, 2 * N> lxx;
        Eigen::Matrix<T, N, N> luu;
        Eigen::Matrix<T, N, 2 * N> lux;

        /// Every matrix and vector zero.
        void setZero();
    };

    /// The shooting problem of a manipulator driven by its joint torques: states x_k = (q_k, v_k) in R^2N at the nodes
    /// k = 0..nodes, controls u_k = tau_k in R^N within the effort limits on the intervals k = 0..nodes-1, from the initial
    /// state x_0. The dynamics are the forward dynamics of the manipulator (ABA) integrated by semi-implicit Euler over dt:
    /// v_{k+1} = v_k + dt ddq(q_k, v_k, u_k), q_{k+1} = q_k + dt v_{k+1}; their Jacobians are analytic, from
    /// computeJointAccelerationsDerivatives. The cost of the running nodes is the sum of the control, state, joint-limit
    /// and running task terms; that of the terminal node the state, joint-limit, terminal task and terminal velocity
    /// terms (ShootingCostWeights). Task is a cost of inverse kinematics: getError(q), getErrorAndJacobian(q, r, J) and
    /// its Residual and Jacobian types, as SingleManipulatorTarget (every tool/target pair) and SingleManipulatorMotorCost.
    /// The problem keeps a reference to the manipulator, which must outlive it.
    template <class T, int N, class Task>
    class ManipulatorShootingProblem
    {
        static_assert(N != Eigen::Dynamic, "ManipulatorShootingProblem: the fixed-size dynamics of Manipulator<T, N>, N a compile-time constant");
        static_assert(std::is_floating_point_v<T>, "ManipulatorShootingProblem: T is float, double or long double");

      public:
        static constexpr int state_size = 2 * N;
        using Vector = Eigen::Matrix<T, N, 1>;
        using Matrix = Eigen::Matrix<T, N, N>;
        using State = Eigen::Matrix<T, 2 * N, 1>;
        using StateMatrix = Eigen::Matrix<T, 2 * N, 2 * N>;
        using ControlJacobian = Eigen::Matrix<T, 2 * N, N>;
        using Derivatives = ShootingNodeDerivatives<T, N>;

        /// Throws std::invalid_argument for fewer than one node, a time step that is not a positive number, or a weight
        /// or margin that is negative or not finite. The reference state of the state term is x0.
        ManipulatorShootingProblem(const Manipulator<T, N> &manipulator, const Task &task, const State &x0,
                                   const ShootingProblemOptions<T> &options = {});

        [[nodiscard]] const Manipulator<T, N> &getManipulator() const;
        [[nodiscard]] const ShootingProblemOptions<T> &getOptions() const;
        [[nodiscard]] int nodes() const;
        [[nodiscard]] T dt() const;

        [[nodiscard]] const State &getInitialState() const;
        void setInitialState(const State &x0);
        /// The reference of the state term (the initial state given to the constructor, unless set).
        [[nodiscard]] const State &getReferenceState() const;
        void setReferenceState(const State &reference);
        [[nodiscard]] const Task &getTask() const;
        void setTask(const Task &task);

        /// The box of the controls: -effort and effort of each joint (an effort limit of 0 or infinity, as a file without
        /// one gives, leaves the joint's torque unbounded).
        [[nodiscard]] const Vector &getControlLowerBound() const;
        [[nodiscard]] const Vector &getControlUpperBound() const;
        /// The band of the joint-limit term: the position limits moved inwards by joint_limit_margin.
        [[nodiscard]] const Vector &getJointBandLowerBound() const;
        [[nodiscard]] const Vector &getJointBandUpperBound() const;

        /// The state after one step of dt from x under the torques u.
        [[nodiscard]] State integrate(const State &x, const Vector &u) const;
        /// The same, with its Jacobians: fx = [[I + dt^2 A_q, dt I + dt^2 A_v], [dt A_q, I + dt A_v]] and
        /// fu = [dt^2 M^-1; dt M^-1] for A_q = d ddq / dq and A_v = d ddq / dv.
        State integrate(const State &x, const Vector &u, StateMatrix &fx, ControlJacobian &fu) const;

        /// g(q) = RNEA(q, 0, 0): the torques that hold the arm still at q.
        [[nodiscard]] Vector gravityTorques(const Vector &q) const;

        /// The terms, each 0.5 w |r|^2 with its weight of ShootingCostWeights; when `derivatives` is given, each adds its
        /// gradient and Gauss-Newton Hessian to it (so that the sum of terms is assembled in place).
        /// Control: r = u - g(q), dr/dq = -dg/dq from computeJointTorquesDerivatives at dq = 0, ddq = 0.
        T controlCost(const State &x, const Vector &u, Derivatives *derivatives = nullptr) const;
        /// State: r = x - x_reference, weighted per block (state_position, state_velocity).
        T stateCost(const State &x, Derivatives *derivatives = nullptr) const;
        /// Joint limits: r_i = q_i - clamp(q_i, band_lower_i, band_upper_i).
        T jointLimitCost(const State &x, Derivatives *derivatives = nullptr) const;
        /// Task: the residual r(q) of Task with weight `weight` (running_task or terminal_task): J^T W r and J^T W J.
        T taskCost(const State &x, const T &weight, Derivatives *derivatives = nullptr) const;
        /// Terminal velocity: r = v.
        T terminalVelocityCost(const State &x, Derivatives *derivatives = nullptr) const;

        /// The cost of a running node and of the terminal node.
        [[nodiscard]] T runningCost(const State &x, const Vector &u) const;
        [[nodiscard]] T terminalCost(const State &x) const;
        /// runningCost(x, u), and integrate(x, u) into next, with one recursion of the dynamics: the control term's
        /// g(q) comes from the articulated-body pass of the step (equal to gravityTorques up to rounding). The solver's
        /// rollouts call it.
        [[nodiscard]] T runningCostAndIntegrate(const State &x, const Vector &u, State &next) const;
        /// The first-order model of a running node (fx, fu and the cost's derivatives) and of the terminal node. The
        /// control term's g(q) and d g / dq come from the recursion of the integrator's Jacobians.
        void runningDerivatives(const State &x, const Vector &u, Derivatives &derivatives) const;
        void terminalDerivatives(const State &x, Derivatives &derivatives) const;

        /// The states of the controls us from the initial state: xs[0] = x0, xs[k + 1] = integrate(xs[k], us[k]).
        void rollout(const std::vector<Vector> &us, std::vector<State> &xs) const;
        /// The default warm start: every control the gravity compensation of the initial configuration (clamped into the
        /// box) and its rollout, which rests at x0 when x0 is at rest.
        void restWarmStart(std::vector<State> &xs, std::vector<Vector> &us) const;
        /// The solver's default warm start: the inverse kinematics of the task from the initial configuration (within
        /// the joint-limit band), a quintic in joint space from x0 to it over the horizon (at rest at both ends), and
        /// the torques of inverse dynamics along it (clamped into the box) for the accelerations of the integrator's
        /// differences. The states are the quintic's: where a clamp or the start's velocity breaks the dynamics the
        /// warm start has gaps, which the feasibility-driven solver closes.
        void taskWarmStart(std::vector<State> &xs, std::vector<Vector> &us) const;
        /// The total cost of states (nodes + 1) and controls (nodes).
        [[nodiscard]] T totalCost(const std::vector<State> &xs, const std::vector<Vector> &us) const;
        /// |r| of the task at the configuration of x.
        [[nodiscard]] T taskResidual(const State &x) const;

      private:
        /// Throws std::invalid_argument for invalid options.
        static void checkOptions(const ShootingProblemOptions<T> &options);
        /// The state after one step of dt from x with the accelerations a: v+ = v + dt a, q+ = q + dt v+.
        [[nodiscard]] State step(const State &x, const Vector &a) const;
        /// fx and fu of that step from the derivatives of the accelerations.
        void stepJacobians(const JointAccelerationsDerivatives<T, N> &a, StateMatrix &fx, ControlJacobian &fu) const;
        /// The control term for the gravity torques g(q) and, when `derivatives` is given, their derivative g_dq.
        T controlCostOf(const Vector &u, const Vector &g, const Matrix *g_dq, Derivatives *derivatives) const;

        const Manipulator<T, N> *manipulator_;
        Task task_;
        ShootingProblemOptions<T> options_;
        State x0_, reference_;
        Vector u_lower_, u_upper_, band_lower_, band_upper_;
    };

}  // namespace gafro
