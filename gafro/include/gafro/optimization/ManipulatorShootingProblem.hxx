#pragma once

#include <cmath>
#include <gafro/optimization/InverseKinematics.hxx>
#include <gafro/optimization/ManipulatorShootingProblem.hpp>
#include <gafro/robot/Manipulator.hxx>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace gafro
{
    template <class T, int N>
    void ShootingNodeDerivatives<T, N>::setZero()
    {
        fx.setZero();
        fu.setZero();
        lx.setZero();
        lu.setZero();
        lxx.setZero();
        luu.setZero();
        lux.setZero();
    }

    template <class T, int N, class Task>
    ManipulatorShootingProblem<T, N, Task>::ManipulatorShootingProblem(const Manipulator<T, N> &manipulator, const Task &task, const State &x0,
                                                                       const ShootingProblemOptions<T> &options)
      : manipulator_(&manipulator), task_(task), options_(options), x0_(x0), reference_(x0)
    {
        checkOptions(options_);
        const T margin = options_.weights.joint_limit_margin;
        for (int i = 0; i < N; ++i)
        {
            const JointLimits<T> &limits = manipulator.getJoint(manipulator.getJointNames()[static_cast<std::size_t>(i)]).getLimits();
            // A file without an effort limit gives 0 (URDF's default) or infinity: the torque is unbounded then.
            const T effort = limits.effort > T(0) ? limits.effort : std::numeric_limits<T>::infinity();
            u_lower_(i) = -effort;
            u_upper_(i) = effort;
            const T lower = manipulator.getJointLimitsMin()(i), upper = manipulator.getJointLimitsMax()(i);
            if (upper - lower > T(2) * margin)
            {
                band_lower_(i) = lower + margin;
                band_upper_(i) = upper - margin;
            }
            else
            {
                band_lower_(i) = band_upper_(i) = T(0.5) * (lower + upper);
            }
        }
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::checkOptions(const ShootingProblemOptions<T> &options)
    {
        if (options.nodes < 1)
        {
            throw std::invalid_argument("ManipulatorShootingProblem: nodes must be at least 1, got " + std::to_string(options.nodes));
        }
        if (!(options.dt > T(0)) || !std::isfinite(options.dt))
        {
            throw std::invalid_argument("ManipulatorShootingProblem: dt must be a positive number, got " + std::to_string(double(options.dt)));
        }
        if (!options.gravity.allFinite())
        {
            throw std::invalid_argument("ManipulatorShootingProblem: gravity must be finite");
        }
        const ShootingCostWeights<T> &w = options.weights;
        const std::pair<const char *, T> weights[] = { { "control", w.control },
                                                       { "state_position", w.state_position },
                                                       { "state_velocity", w.state_velocity },
                                                       { "joint_limits", w.joint_limits },
                                                       { "joint_limit_margin", w.joint_limit_margin },
                                                       { "running_task", w.running_task },
                                                       { "terminal_task", w.terminal_task },
                                                       { "terminal_velocity", w.terminal_velocity } };
        for (const auto &[name, value] : weights)
        {
            if (!(value >= T(0)) || !std::isfinite(value))
            {
                throw std::invalid_argument(std::string("ManipulatorShootingProblem: the weight ") + name + " must be a finite number >= 0, got " +
                                            std::to_string(double(value)));
            }
        }
    }

    template <class T, int N, class Task>
    const Manipulator<T, N> &ManipulatorShootingProblem<T, N, Task>::getManipulator() const
    {
        return *manipulator_;
    }

    template <class T, int N, class Task>
    const ShootingProblemOptions<T> &ManipulatorShootingProblem<T, N, Task>::getOptions() const
    {
        return options_;
    }

    template <class T, int N, class Task>
    int ManipulatorShootingProblem<T, N, Task>::nodes() const
    {
        return options_.nodes;
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::dt() const
    {
        return options_.dt;
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::getInitialState() const -> const State &
    {
        return x0_;
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::setInitialState(const State &x0)
    {
        x0_ = x0;
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::getReferenceState() const -> const State &
    {
        return reference_;
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::setReferenceState(const State &reference)
    {
        reference_ = reference;
    }

    template <class T, int N, class Task>
    const Task &ManipulatorShootingProblem<T, N, Task>::getTask() const
    {
        return task_;
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::setTask(const Task &task)
    {
        task_ = task;
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::getControlLowerBound() const -> const Vector &
    {
        return u_lower_;
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::getControlUpperBound() const -> const Vector &
    {
        return u_upper_;
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::getJointBandLowerBound() const -> const Vector &
    {
        return band_lower_;
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::getJointBandUpperBound() const -> const Vector &
    {
        return band_upper_;
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::step(const State &x, const Vector &a) const -> State
    {
        const Vector v_next = x.template tail<N>() + options_.dt * a;
        State next;
        next << x.template head<N>() + options_.dt * v_next, v_next;
        return next;
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::stepJacobians(const JointAccelerationsDerivatives<T, N> &a, StateMatrix &fx,
                                                               ControlJacobian &fu) const
    {
        // v+ = v + dt ddq(q, v, u) and q+ = q + dt v+: the rows of q+ are the identity's plus dt times those of v+.
        const T dt = options_.dt;
        const Matrix identity = Matrix::Identity();
        fx.template bottomLeftCorner<N, N>() = dt * a.dq;
        fx.template bottomRightCorner<N, N>() = identity + dt * a.dv;
        fx.template topLeftCorner<N, N>() = identity + dt * fx.template bottomLeftCorner<N, N>();
        fx.template topRightCorner<N, N>() = dt * fx.template bottomRightCorner<N, N>();
        fu.template bottomRows<N>() = dt * a.dtau;
        fu.template topRows<N>() = dt * fu.template bottomRows<N>();
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::integrate(const State &x, const Vector &u) const -> State
    {
        const Vector q = x.template head<N>();
        const Vector v = x.template tail<N>();
        return step(x, manipulator_->computeJointAccelerations(q, v, u, options_.gravity));
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::integrate(const State &x, const Vector &u, StateMatrix &fx, ControlJacobian &fu) const -> State
    {
        const Vector q = x.template head<N>();
        const Vector v = x.template tail<N>();
        const JointAccelerationsDerivatives<T, N> a = manipulator_->computeJointAccelerationsDerivatives(q, v, u, options_.gravity);
        stepJacobians(a, fx, fu);
        return step(x, a.ddq);
    }

    template <class T, int N, class Task>
    auto ManipulatorShootingProblem<T, N, Task>::gravityTorques(const Vector &q) const -> Vector
    {
        const Vector zero = Vector::Zero();
        return manipulator_->computeJointTorques(q, zero, zero, options_.gravity);
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::controlCost(const State &x, const Vector &u, Derivatives *derivatives) const
    {
        if (options_.weights.control == T(0))
        {
            return T(0);
        }
        const Vector q = x.template head<N>();
        if (derivatives == nullptr)
        {
            return controlCostOf(u, gravityTorques(q), nullptr, nullptr);
        }
        const Vector zero = Vector::Zero();
        const JointTorquesDerivatives<T, N> g = manipulator_->computeJointTorquesDerivatives(q, zero, zero, options_.gravity);
        return controlCostOf(u, g.tau, &g.dq, derivatives);
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::controlCostOf(const Vector &u, const Vector &g, const Matrix *g_dq, Derivatives *derivatives) const
    {
        const T w = options_.weights.control;
        if (w == T(0))
        {
            return T(0);
        }
        const Vector r = u - g;
        if (derivatives != nullptr)
        {
            // r depends on q through -g(q): dr/dq = -dg/dq, dr/du = I.
            const Vector gradient_q = g_dq->transpose() * r;
            const Matrix hessian_q = g_dq->transpose() * *g_dq;
            derivatives->lu += w * r;
            derivatives->lx.template head<N>() -= w * gradient_q;
            derivatives->luu.diagonal().array() += w;
            derivatives->lxx.template topLeftCorner<N, N>() += w * hessian_q;
            derivatives->lux.template leftCols<N>() -= w * *g_dq;
        }
        return T(0.5) * w * r.squaredNorm();
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::stateCost(const State &x, Derivatives *derivatives) const
    {
        const T wq = options_.weights.state_position, wv = options_.weights.state_velocity;
        const State r = x - reference_;
        if (derivatives != nullptr)
        {
            for (int i = 0; i < N; ++i)
            {
                derivatives->lx(i) += wq * r(i);
                derivatives->lx(N + i) += wv * r(N + i);
                derivatives->lxx(i, i) += wq;
                derivatives->lxx(N + i, N + i) += wv;
            }
        }
        return T(0.5) * (wq * r.template head<N>().squaredNorm() + wv * r.template tail<N>().squaredNorm());
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::jointLimitCost(const State &x, Derivatives *derivatives) const
    {
        const T w = options_.weights.joint_limits;
        T value = T(0);
        for (int i = 0; i < N; ++i)
        {
            T r = T(0);
            if (x(i) < band_lower_(i))
            {
                r = x(i) - band_lower_(i);
            }
            else if (x(i) > band_upper_(i))
            {
                r = x(i) - band_upper_(i);
            }
            if (r == T(0))
            {
                continue;
            }
            value += T(0.5) * w * r * r;
            if (derivatives != nullptr)
            {
                derivatives->lx(i) += w * r;
                derivatives->lxx(i, i) += w;
            }
        }
        return value;
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::taskCost(const State &x, const T &weight, Derivatives *derivatives) const
    {
        if (weight == T(0))
        {
            return T(0);
        }
        const Vector q = x.template head<N>();
        typename Task::Residual r;
        if (derivatives == nullptr)
        {
            r = task_.getError(q);
            return T(0.5) * weight * r.squaredNorm();
        }
        typename Task::Jacobian j;
        task_.getErrorAndJacobian(q, r, j);
        const Vector gradient = j.transpose() * r;
        const Matrix hessian = j.transpose() * j;
        derivatives->lx.template head<N>() += weight * gradient;
        derivatives->lxx.template topLeftCorner<N, N>() += weight * hessian;
        return T(0.5) * weight * r.squaredNorm();
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::terminalVelocityCost(const State &x, Derivatives *derivatives) const
    {
        const T w = options_.weights.terminal_velocity;
        if (derivatives != nullptr)
        {
            for (int i = 0; i < N; ++i)
            {
                derivatives->lx(N + i) += w * x(N + i);
                derivatives->lxx(N + i, N + i) += w;
            }
        }
        return T(0.5) * w * x.template tail<N>().squaredNorm();
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::runningCost(const State &x, const Vector &u) const
    {
        return controlCost(x, u) + stateCost(x) + jointLimitCost(x) + taskCost(x, options_.weights.running_task);
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::terminalCost(const State &x) const
    {
        return stateCost(x) + jointLimitCost(x) + taskCost(x, options_.weights.terminal_task) + terminalVelocityCost(x);
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::runningCostAndIntegrate(const State &x, const Vector &u, State &next) const
    {
        const Vector q = x.template head<N>();
        const Vector v = x.template tail<N>();
        Vector g;
        next = step(x, manipulator_->computeJointAccelerationsAndGravity(q, v, u, options_.gravity, g));
        // The terms in runningCost's order.
        return controlCostOf(u, g, nullptr, nullptr) + stateCost(x) + jointLimitCost(x) + taskCost(x, options_.weights.running_task);
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::runningDerivatives(const State &x, const Vector &u, Derivatives &derivatives) const
    {
        derivatives.setZero();
        // The integrator's Jacobians and the control term's g(q), d g / dq from one recursion of the dynamics' derivatives.
        const Vector q = x.template head<N>();
        const Vector v = x.template tail<N>();
        JointTorquesDerivatives<T, N> g;
        const JointAccelerationsDerivatives<T, N> a = manipulator_->computeJointAccelerationsDerivativesAndGravity(q, v, u, options_.gravity, g);
        stepJacobians(a, derivatives.fx, derivatives.fu);
        (void)controlCostOf(u, g.tau, &g.dq, &derivatives);
        (void)stateCost(x, &derivatives);
        (void)jointLimitCost(x, &derivatives);
        (void)taskCost(x, options_.weights.running_task, &derivatives);
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::terminalDerivatives(const State &x, Derivatives &derivatives) const
    {
        derivatives.setZero();
        (void)stateCost(x, &derivatives);
        (void)jointLimitCost(x, &derivatives);
        (void)taskCost(x, options_.weights.terminal_task, &derivatives);
        (void)terminalVelocityCost(x, &derivatives);
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::rollout(const std::vector<Vector> &us, std::vector<State> &xs) const
    {
        xs.resize(us.size() + 1);
        xs[0] = x0_;
        for (std::size_t k = 0; k < us.size(); ++k)
        {
            xs[k + 1] = integrate(xs[k], us[k]);
        }
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::restWarmStart(std::vector<State> &xs, std::vector<Vector> &us) const
    {
        const Vector q = x0_.template head<N>();
        const Vector hold = gravityTorques(q).cwiseMax(u_lower_).cwiseMin(u_upper_);
        us.assign(static_cast<std::size_t>(options_.nodes), hold);
        rollout(us, xs);
    }

    template <class T, int N, class Task>
    void ManipulatorShootingProblem<T, N, Task>::taskWarmStart(std::vector<State> &xs, std::vector<Vector> &us) const
    {
        const int n = options_.nodes;
        const Vector q0 = x0_.template head<N>();
        const Vector start = q0.cwiseMax(band_lower_).cwiseMin(band_upper_);
        const Vector goal = solveInverseKinematics(*manipulator_, task_, start).q;
        const Vector delta = goal.cwiseMax(band_lower_).cwiseMin(band_upper_) - q0;
        std::vector<Vector> qs(static_cast<std::size_t>(n + 2));
        for (int k = 0; k <= n + 1; ++k)
        {
            // s(t) = 10 t^3 - 15 t^4 + 6 t^5: zero velocity and acceleration at both ends; one node at rest after the end.
            const T t = std::min(T(1), T(k) / T(n));
            qs[static_cast<std::size_t>(k)] = q0 + (t * t * t * (T(10) + t * (T(-15) + T(6) * t))) * delta;
        }
        xs.assign(static_cast<std::size_t>(n + 1), x0_);
        us.assign(static_cast<std::size_t>(n), Vector::Zero());
        const T dt = options_.dt;
        for (int k = 1; k <= n; ++k)
        {
            const std::size_t i = static_cast<std::size_t>(k);
            xs[i] << qs[i], (qs[i] - qs[i - 1]) / dt;
        }
        for (int k = 0; k < n; ++k)
        {
            // Semi-implicit Euler: v_{k+1} = v_k + dt a_k, so a_k = (v_{k+1} - v_k) / dt.
            const std::size_t i = static_cast<std::size_t>(k);
            const Vector v = xs[i].template tail<N>();
            const Vector a = (Vector(xs[i + 1].template tail<N>()) - v) / dt;
            us[i] = manipulator_->computeJointTorques(Vector(xs[i].template head<N>()), v, a, options_.gravity).cwiseMax(u_lower_).cwiseMin(u_upper_);
        }
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::totalCost(const std::vector<State> &xs, const std::vector<Vector> &us) const
    {
        if (static_cast<int>(xs.size()) != options_.nodes + 1 || static_cast<int>(us.size()) != options_.nodes)
        {
            throw std::invalid_argument("ManipulatorShootingProblem::totalCost: " + std::to_string(xs.size()) + " states and " +
                                        std::to_string(us.size()) + " controls, expected " + std::to_string(options_.nodes + 1) + " and " +
                                        std::to_string(options_.nodes));
        }
        T cost = T(0);
        for (int k = 0; k < options_.nodes; ++k)
        {
            cost += runningCost(xs[static_cast<std::size_t>(k)], us[static_cast<std::size_t>(k)]);
        }
        return cost + terminalCost(xs.back());
    }

    template <class T, int N, class Task>
    T ManipulatorShootingProblem<T, N, Task>::taskResidual(const State &x) const
    {
        const Vector q = x.template head<N>();
        return task_.getError(q).norm();
    }

}  // namespace gafro
