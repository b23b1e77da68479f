#pragma once

#include <algorithm>
#include <gafro/optimization/BoxFddp.hxx>
#include <gafro/optimization/ModelPredictiveControl.hpp>

namespace gafro
{
    template <class T, int N, class Task>
    ModelPredictiveControl<T, N, Task>::ModelPredictiveControl(const Manipulator<T, N> &manipulator, const Task &task, const State &x0,
                                                               const ShootingProblemOptions<T> &problem_options,
                                                               const ModelPredictiveControlOptions<T> &options)
      : problem_(manipulator, task, x0, problem_options), options_(options), solver_(options.solver)
    {}

    template <class T, int N, class Task>
    auto ModelPredictiveControl<T, N, Task>::step(const State &x_measured, const Task &task) -> Vector
    {
        problem_.setInitialState(x_measured);
        problem_.setTask(task);
        BoxFddpOptions<T> solver_options = options_.solver;
        if (ticks_ == 0 || xs_.empty())
        {
            solver_options.max_iterations = options_.first_tick_iterations;
            problem_.restWarmStart(xs_, us_);
        }
        else
        {
            solver_options.max_iterations = options_.iterations_per_tick;
            shift();
        }
        solver_.setOptions(solver_options);
        last_ = solver_.solve(problem_, xs_, us_);
        if (last_.status != OptimalControlStatus::invalid_input)
        {
            xs_ = last_.xs;
            us_ = last_.us;
        }
        ++ticks_;
        return us_.front();
    }

    template <class T, int N, class Task>
    void ModelPredictiveControl<T, N, Task>::shift()
    {
        for (std::size_t k = 0; k + 1 < xs_.size(); ++k)
        {
            xs_[k] = xs_[k + 1];
        }
        for (std::size_t k = 0; k + 1 < us_.size(); ++k)
        {
            us_[k] = us_[k + 1];
        }
    }

    template <class T, int N, class Task>
    auto ModelPredictiveControl<T, N, Task>::getProblem() const -> const Problem &
    {
        return problem_;
    }

    template <class T, int N, class Task>
    const ModelPredictiveControlOptions<T> &ModelPredictiveControl<T, N, Task>::getOptions() const
    {
        return options_;
    }

    template <class T, int N, class Task>
    const BoxFddpResult<T, N> &ModelPredictiveControl<T, N, Task>::getLastResult() const
    {
        return last_;
    }

    template <class T, int N, class Task>
    int ModelPredictiveControl<T, N, Task>::ticks() const
    {
        return ticks_;
    }

    template <class T, int N, class Task>
    void ModelPredictiveControl<T, N, Task>::reset()
    {
        ticks_ = 0;
        xs_.clear();
        us_.clear();
    }

    namespace detail
    {
        /// The plant: `substeps` semi-implicit Euler steps of dt / substeps of the manipulator's forward dynamics under u.
        template <class T, int N>
        Eigen::Matrix<T, 2 * N, 1> plantStep(const Manipulator<T, N> &manipulator, const Eigen::Matrix<T, 2 * N, 1> &x,
                                             const Eigen::Matrix<T, N, 1> &u, const Eigen::Matrix<T, 3, 1> &gravity, const T &dt, int substeps)
        {
            using Vector = Eigen::Matrix<T, N, 1>;
            Vector q = x.template head<N>();
            Vector v = x.template tail<N>();
            const T h = dt / T(substeps);
            for (int s = 0; s < substeps; ++s)
            {
                const Vector a = manipulator.computeJointAccelerations(q, v, u, gravity);
                v += h * a;
                q += h * v;
            }
            Eigen::Matrix<T, 2 * N, 1> next;
            next << q, v;
            return next;
        }

        /// Where the end-effector motor at q puts a point of the end-effector frame.
        template <class T, int N>
        Eigen::Matrix<T, 3, 1> toolPosition(const Manipulator<T, N> &manipulator, const Eigen::Matrix<T, N, 1> &q,
                                            const Eigen::Matrix<T, 3, 1> &point)
        {
            const Motor<T> m = manipulator.getEEMotor(q);
            const Eigen::Matrix<T, 3, 3> rotation = m.getRotor().toRotationMatrix();
            return rotation * point + m.getTranslation();
        }
    }  // namespace detail

    template <class T, int N, class Task, class TaskAt>
    std::vector<ClosedLoopTick<T, N>> simulateClosedLoop(ModelPredictiveControl<T, N, Task> &mpc,
                                                         const typename ModelPredictiveControl<T, N, Task>::State &x0, int ticks,
                                                         const TaskAt &task_at, const ClosedLoopOptions<T> &options)
    {
        using Vector = Eigen::Matrix<T, N, 1>;
        const auto &problem = mpc.getProblem();
        const Manipulator<T, N> &manipulator = problem.getManipulator();
        const int substeps = std::max(1, options.substeps);
        std::vector<ClosedLoopTick<T, N>> trajectory;
        trajectory.reserve(static_cast<std::size_t>(std::max(0, ticks)));
        Eigen::Matrix<T, 2 * N, 1> x = x0;
        for (int i = 0; i < ticks; ++i)
        {
            ClosedLoopTick<T, N> tick;
            tick.time = T(i) * problem.dt();
            tick.x = x;
            const Vector q = x.template head<N>();
            tick.tool = detail::toolPosition<T, N>(manipulator, q, options.tool_point);
            const auto begin = std::chrono::steady_clock::now();
            tick.u = mpc.step(x, task_at(tick.time));
            tick.seconds = detail::secondsSince(begin);
            tick.iterations = mpc.getLastResult().iterations;
            tick.status = mpc.getLastResult().status;
            x = detail::plantStep<T, N>(manipulator, x, tick.u, problem.getOptions().gravity, problem.dt(), substeps);
            trajectory.push_back(tick);
        }
        return trajectory;
    }

}  // namespace gafro
