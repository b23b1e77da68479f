// Model predictive control of a manipulator with box-FDDP, and its closed loop with the manipulator's own dynamics.
#pragma once

#include <gafro/optimization/BoxFddp.hpp>
#include <vector>

namespace gafro
{
    template <class T>
    struct ModelPredictiveControlOptions
    {
        /// Box-FDDP iterations of each tick after the first, each from the previous solution shifted by one node.
        int iterations_per_tick = 1;
        /// Iterations of the first tick, which has no previous solution: it starts from rest (the rest warm start).
        int first_tick_iterations = 20;
        /// The solver's parameters; its max_iterations is replaced by the two above.
        BoxFddpOptions<T> solver;
    };

    /// Receding-horizon control: each tick sets the measured state as the initial state and the task, shifts the previous
    /// solution by one node (the last node duplicated), runs at most iterations_per_tick box-FDDP iterations from it and
    /// returns the first control. The reference of the state term stays the state given to the constructor.
    template <class T, int N, class Task>
    class ModelPredictiveControl
    {
      public:
        using Problem = ManipulatorShootingProblem<T, N, Task>;
        using State = typename Problem::State;
        using Vector = typename Problem::Vector;

        ModelPredictiveControl(const Manipulator<T, N> &manipulator, const Task &task, const State &x0,
                               const ShootingProblemOptions<T> &problem_options = {}, const ModelPredictiveControlOptions<T> &options = {});

        /// One tick: the torques to apply now, within the effort limits. When the solve fails (a measured state that is not
        /// finite) the shifted previous solution's first control is returned.
        Vector step(const State &x_measured, const Task &task);

        [[nodiscard]] const Problem &getProblem() const;
        [[nodiscard]] const ModelPredictiveControlOptions<T> &getOptions() const;
        /// The solve of the last tick (its status, iterations, costs, timings, xs and us).
        [[nodiscard]] const BoxFddpResult<T, N> &getLastResult() const;
        /// The number of ticks since construction or reset().
        [[nodiscard]] int ticks() const;
        /// Forgets the previous solution: the next tick starts from rest, as the first.
        void reset();

      private:
        /// The previous solution moved one node earlier, the last node duplicated.
        void shift();

        Problem problem_;
        ModelPredictiveControlOptions<T> options_;
        BoxFddp<T, N, Task> solver_;
        BoxFddpResult<T, N> last_;
        std::vector<State> xs_;
        std::vector<Vector> us_;
        int ticks_ = 0;
    };

    template <class T>
    struct ClosedLoopOptions
    {
        /// Integration steps of the plant per control tick (of dt / substeps each); 1 integrates as the model does.
        int substeps = 1;
        /// The point whose position each tick records, in the end-effector frame.
        Eigen::Matrix<T, 3, 1> tool_point = Eigen::Matrix<T, 3, 1>::Zero();
    };

    /// One tick of a closed loop.
    template <class T, int N>
    struct ClosedLoopTick
    {
        T time = T(0);                 ///< t = tick dt (s)
        Eigen::Matrix<T, 2 * N, 1> x;  ///< the state measured at t
        Eigen::Matrix<T, N, 1> u;      ///< the torques applied from t to t + dt
        Eigen::Matrix<T, 3, 1> tool;   ///< the tool point at t, in the root frame
        double seconds = 0.0;          ///< the wall-clock time of the controller's tick
        int iterations = 0;            ///< the solver's iterations in the tick
        OptimalControlStatus status = OptimalControlStatus::invalid_input;
    };

    /// Runs mpc in closed loop for `ticks` ticks from x0. The plant is the forward dynamics of the same manipulator
    /// (ABA, the problem's gravity) integrated by the same semi-implicit Euler over dt, in options.substeps steps; each
    /// tick measures the state exactly, asks mpc.step(x, task_at(t)) for the torques and holds them over the tick.
    /// task_at(t) returns the Task at time t.
    template <class T, int N, class Task, class TaskAt>
    std::vector<ClosedLoopTick<T, N>> simulateClosedLoop(ModelPredictiveControl<T, N, Task> &mpc,
                                                         const typename ModelPredictiveControl<T, N, Task>::State &x0, int ticks,
                                                         const TaskAt &task_at, const ClosedLoopOptions<T> &options = {});

}  // namespace gafro
