#pragma once

#include <algorithm>
#include <cmath>
#include <gafro/algebra/Tolerance.hpp>
#include <gafro/optimization/BoxFddp.hpp>
#include <gafro/optimization/ManipulatorShootingProblem.hxx>

namespace gafro
{
    inline const char *toString(OptimalControlStatus status)
    {
        switch (status)
        {
            case OptimalControlStatus::converged:
                return "converged";
            case OptimalControlStatus::iteration_limit:
                return "iteration limit";
            case OptimalControlStatus::stalled:
                return "stalled";
            case OptimalControlStatus::invalid_input:
                return "invalid input";
        }
        return "unknown";
    }

    namespace detail
    {
        inline double secondsSince(const std::chrono::steady_clock::time_point &start)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }

        /// 0.5 x^T h x + g^T x.
        template <class T, int N>
        T boxQpValue(const Eigen::Matrix<T, N, N> &h, const Eigen::Matrix<T, N, 1> &g, const Eigen::Matrix<T, N, 1> &x)
        {
            const Eigen::Matrix<T, N, 1> hx = h * x;
            return T(0.5) * x.dot(hx) + g.dot(x);
        }

        /// The free set at qp.x for the gradient there, and the factor of h on it; false when it does not factor.
        /// `factored` says that qp.factor holds the factor of this h on qp.free (and is set when it does on return): the
        /// same free set keeps it, the same matrix as it would factor again.
        template <class T, int N>
        bool factorFreeSet(const Eigen::Matrix<T, N, N> &h, const Eigen::Matrix<T, N, 1> &gradient, const Eigen::Matrix<T, N, 1> &lower,
                           const Eigen::Matrix<T, N, 1> &upper, BoxQp<T, N> &qp, bool &factored)
        {
            Eigen::Matrix<bool, N, 1> free_set;
            for (int i = 0; i < N; ++i)
            {
                const bool at_lower = qp.x(i) <= lower(i) && gradient(i) > T(0);
                const bool at_upper = qp.x(i) >= upper(i) && gradient(i) < T(0);
                free_set(i) = !(at_lower || at_upper);
            }
            if (factored && free_set == qp.free)
            {
                return true;
            }
            qp.free = free_set;
            Eigen::Matrix<T, N, N> reduced = h;
            for (int i = 0; i < N; ++i)
            {
                if (!qp.free(i))
                {
                    reduced.row(i).setZero();
                    reduced.col(i).setZero();
                    reduced(i, i) = T(1);
                }
            }
            qp.factor.compute(reduced);
            factored = qp.factor.info() == Eigen::Success;
            return factored;
        }

        /// x moved by the first step of the backtracking along `step`, projected on the box, that decreases the value
        /// sufficiently (Armijo along the projected arc); false when none does.
        template <class T, int N>
        bool projectedBoxQpStep(const Eigen::Matrix<T, N, N> &h, const Eigen::Matrix<T, N, 1> &g, const Eigen::Matrix<T, N, 1> &lower,
                                const Eigen::Matrix<T, N, 1> &upper, const Eigen::Matrix<T, N, 1> &gradient, const Eigen::Matrix<T, N, 1> &step,
                                const BoxFddpOptions<T> &options, Eigen::Matrix<T, N, 1> &x)
        {
            const T value = boxQpValue<T, N>(h, g, x);
            T alpha = T(1);
            for (int i = 0; i < options.line_search_steps; ++i, alpha *= options.step_reduction)
            {
                const Eigen::Matrix<T, N, 1> moved = x + alpha * step;
                const Eigen::Matrix<T, N, 1> candidate = moved.cwiseMax(lower).cwiseMin(upper);
                const Eigen::Matrix<T, N, 1> change = candidate - x;
                if (boxQpValue<T, N>(h, g, candidate) <= value + options.armijo * gradient.dot(change))
                {
                    x = candidate;
                    return true;
                }
            }
            return false;
        }

        template <class T, int N>
        bool solveBoxQp(const Eigen::Matrix<T, N, N> &h, const Eigen::Matrix<T, N, 1> &g, const Eigen::Matrix<T, N, 1> &lower,
                        const Eigen::Matrix<T, N, 1> &upper, const BoxFddpOptions<T> &options, BoxQp<T, N> &qp)
        {
            using Vector = Eigen::Matrix<T, N, 1>;
            qp.x = qp.x.cwiseMax(lower).cwiseMin(upper);
            bool factored = false;  // qp.factor is the last node's until the first factorisation
            for (int iteration = 0; iteration < options.box_qp_iterations; ++iteration)
            {
                const Vector gradient = g + h * qp.x;
                if (!factorFreeSet<T, N>(h, gradient, lower, upper, qp, factored))
                {
                    return false;
                }
                // The Newton step of the free controls, the clamped ones held.
                Vector rhs = -gradient;
                for (int i = 0; i < N; ++i)
                {
                    if (!qp.free(i))
                    {
                        rhs(i) = T(0);
                    }
                }
                const Vector step = qp.factor.solve(rhs);
                const T scale = T(1) + qp.x.cwiseAbs().maxCoeff();
                if (step.cwiseAbs().maxCoeff() <= T(Tolerance<T>::regularisation()) * scale)
                {
                    return true;  // the free set and the factor are those of qp.x
                }
                if (!projectedBoxQpStep<T, N>(h, g, lower, upper, gradient, step, options, qp.x))
                {
                    break;
                }
            }
            const Vector gradient = g + h * qp.x;
            return factorFreeSet<T, N>(h, gradient, lower, upper, qp, factored);
        }
    }  // namespace detail

    template <class T, int N, class Task>
    BoxFddp<T, N, Task>::BoxFddp(const BoxFddpOptions<T> &options) : options_(options)
    {}

    template <class T, int N, class Task>
    const BoxFddpOptions<T> &BoxFddp<T, N, Task>::getOptions() const
    {
        return options_;
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::setOptions(const BoxFddpOptions<T> &options)
    {
        options_ = options;
    }

    template <class T, int N, class Task>
    auto BoxFddp<T, N, Task>::getFeedbackGains() const -> const std::vector<Gain> &
    {
        return gains_;
    }

    template <class T, int N, class Task>
    auto BoxFddp<T, N, Task>::getFeedforward() const -> const std::vector<Vector> &
    {
        return feedforward_;
    }

    template <class T, int N, class Task>
    auto BoxFddp<T, N, Task>::solve(const Problem &problem) -> Result
    {
        std::vector<State> xs;
        std::vector<Vector> us;
        problem.taskWarmStart(xs, us);
        return solve(problem, xs, us);
    }

    template <class T, int N, class Task>
    auto BoxFddp<T, N, Task>::solve(const Problem &problem, const std::vector<State> &xs, const std::vector<Vector> &us) -> Result
    {
        Result result;
        if (!start(problem, xs, us, result))
        {
            result.status = OptimalControlStatus::invalid_input;
            result.xs = xs;
            result.us = us;
            return result;
        }
        while (result.status == OptimalControlStatus::iteration_limit && result.iterations < options_.max_iterations)
        {
            iterate(problem, result);
        }
        finish(result);
        return result;
    }

    template <class T, int N, class Task>
    bool BoxFddp<T, N, Task>::start(const Problem &problem, const std::vector<State> &xs, const std::vector<Vector> &us, Result &result)
    {
        const int n = problem.nodes();
        if (static_cast<int>(xs.size()) != n + 1 || static_cast<int>(us.size()) != n || !problem.getInitialState().allFinite())
        {
            return false;
        }
        const bool finite_states = std::all_of(xs.begin(), xs.end(), [](const State &x) { return x.allFinite(); });
        const bool finite_controls = std::all_of(us.begin(), us.end(), [](const Vector &u) { return u.allFinite(); });
        if (!finite_states || !finite_controls)
        {
            return false;
        }
        resize(n);
        xs_ = xs;
        us_ = us;
        xs_[0] = problem.getInitialState();
        for (Vector &u : us_)
        {
            u = u.cwiseMax(problem.getControlLowerBound()).cwiseMin(problem.getControlUpperBound());
        }
        const auto begin = Clock::now();
        cost_ = calc(problem);
        result.timings.calc += detail::secondsSince(begin);
        if (!std::isfinite(cost_))
        {
            return false;
        }
        result.costs.reserve(static_cast<std::size_t>(std::max(options_.max_iterations, 0)) + 1);  // one allocation per solve
        result.costs.push_back(cost_);
        mu_ = std::max(options_.initial_regularisation, options_.min_regularisation);
        g_ = h_ = T(0);
        derivatives_current_ = false;
        result.status = OptimalControlStatus::iteration_limit;
        return true;
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::resize(int nodes)
    {
        const std::size_t n = static_cast<std::size_t>(nodes);
        xs_try_.resize(n + 1);
        gaps_.assign(n + 1, State::Zero());
        vx_.resize(n + 1);
        vxx_.resize(n + 1);
        derivatives_.resize(n + 1);
        us_try_.resize(n);
        feedforward_.assign(n, Vector::Zero());
        gains_.assign(n, Gain::Zero());
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::iterate(const Problem &problem, Result &result)
    {
        if (!derivatives_current_)
        {
            const auto begin = Clock::now();
            calcDiff(problem);
            result.timings.calc_diff += detail::secondsSince(begin);
            ++result.timings.calc_diff_count;
            derivatives_current_ = true;
        }
        const bool factored = backwardPassRegularised(problem, result);
        ++result.iterations;
        if (!factored)
        {
            result.status = OptimalControlStatus::stalled;
        }
        else if (feasible_ && std::abs(g_) <= options_.tolerance)
        {
            result.status = OptimalControlStatus::converged;
        }
        else
        {
            const auto begin = Clock::now();
            const bool accepted = lineSearch(problem, result);
            result.timings.forward_pass += detail::secondsSince(begin);
            if (!accepted && !increaseRegularisation())
            {
                result.status = OptimalControlStatus::stalled;
            }
        }
        result.costs.push_back(cost_);
    }

    template <class T, int N, class Task>
    bool BoxFddp<T, N, Task>::backwardPassRegularised(const Problem &problem, Result &result)
    {
        const auto begin = Clock::now();
        bool factored = backwardPass(problem);
        ++result.timings.backward_pass_count;
        while (!factored && increaseRegularisation())
        {
            factored = backwardPass(problem);
            ++result.timings.backward_pass_count;
        }
        if (factored)
        {
            expectedModel(problem);
        }
        result.timings.backward_pass += detail::secondsSince(begin);
        return factored;
    }

    template <class T, int N, class Task>
    T BoxFddp<T, N, Task>::calc(const Problem &problem)
    {
        const int n = problem.nodes();
        T cost = T(0);
        gaps_[0].setZero();
        State next;
        for (int k = 0; k < n; ++k)
        {
            cost += problem.runningCostAndIntegrate(xs_[k], us_[k], next);
            gaps_[k + 1] = next - xs_[k + 1];
        }
        cost += problem.terminalCost(xs_[n]);
        const T gap = largestGap();
        feasible_ = gap <= options_.feasibility_tolerance;
        return std::isfinite(gap) ? cost : std::numeric_limits<T>::infinity();
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::calcDiff(const Problem &problem)
    {
        const int n = problem.nodes();
        for (int k = 0; k < n; ++k)
        {
            problem.runningDerivatives(xs_[k], us_[k], derivatives_[k]);
        }
        problem.terminalDerivatives(xs_[n], derivatives_[n]);
    }

    template <class T, int N, class Task>
    bool BoxFddp<T, N, Task>::backwardPass(const Problem &problem)
    {
        const int n = problem.nodes();
        vx_[n] = derivatives_[n].lx;
        vxx_[n] = derivatives_[n].lxx;
        for (int k = n - 1; k >= 0; --k)
        {
            if (!backwardNode(problem, k))
            {
                return false;
            }
        }
        return true;
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::actionValue(const Problem &problem, int k, ActionValue &value) const
    {
        // Semi-implicit Euler gives fx = [[I, 0], [0, 0]] + P^T B_x and fu = P^T B_u for P = [dt I, I] and the bottom
        // rows B_x (N x 2N), B_u (N x N) of fx, fu (ShootingNodeDerivatives): with V = Vxx_{k+1}, V fx = [V_L, 0] + (V P^T)
        // B_x and fx^T X = [X_top; 0] + B_x^T (P X), so that Q takes products of N x 2N blocks, half the work of the
        // 2N x 2N products fx^T (V fx).
        const Derivatives &d = derivatives_[k];
        const T dt = problem.dt();
        const auto bx = d.fx.template bottomRows<N>();
        const auto bu = d.fu.template bottomRows<N>();
        const StateMatrix &v = vxx_[k + 1];
        // The value of the next node, expanded about the state the dynamics reach: its gradient moved by the gap.
        const State vx_next = vx_[k + 1] + v * gaps_[k + 1];
        const Vector p_vx = dt * vx_next.template head<N>() + vx_next.template tail<N>();
        value.qx = d.lx;
        value.qx.template head<N>() += vx_next.template head<N>();
        value.qx.noalias() += bx.transpose() * p_vx;
        value.qu = d.lu;
        value.qu.noalias() += bu.transpose() * p_vx;
        const ControlJacobian v_pt = dt * v.template leftCols<N>() + v.template rightCols<N>();  // V P^T
        StateMatrix v_fx;
        v_fx.noalias() = v_pt * bx;
        v_fx.template leftCols<N>() += v.template leftCols<N>();
        const Gain p_v_fx = dt * v_fx.template topRows<N>() + v_fx.template bottomRows<N>();  // P V fx
        value.qxx = d.lxx;
        value.qxx.template topRows<N>() += v_fx.template topRows<N>();
        value.qxx.noalias() += bx.transpose() * p_v_fx;
        const Matrix p_v_pt = dt * v_pt.template topRows<N>() + v_pt.template bottomRows<N>();  // P V P^T
        const Matrix p_v_pt_bu = p_v_pt * bu;
        value.quu = d.luu;
        value.quu.noalias() += bu.transpose() * p_v_pt_bu;
        value.qux = d.lux;
        value.qux.noalias() += bu.transpose() * p_v_fx;
    }

    template <class T, int N, class Task>
    bool BoxFddp<T, N, Task>::backwardNode(const Problem &problem, int k)
    {
        ActionValue value;
        actionValue(problem, k, value);
        Matrix regularised = value.quu;
        regularised.diagonal().array() += mu_;
        // The controls' step within the box about us_[k], from the last iteration's step.
        const Vector lower = problem.getControlLowerBound() - us_[k];
        const Vector upper = problem.getControlUpperBound() - us_[k];
        qp_.x = feedforward_[k];
        if (!detail::solveBoxQp<T, N>(regularised, value.qu, lower, upper, options_, qp_))
        {
            return false;
        }
        feedforward_[k] = qp_.x;
        // The feedback of the free controls; the rows of clamped controls are zero.
        Gain rhs = -value.qux;
        for (int i = 0; i < N; ++i)
        {
            if (!qp_.free(i))
            {
                rhs.row(i).setZero();
            }
        }
        gains_[k] = qp_.factor.solve(rhs);
        const Gain &gain = gains_[k];
        const Vector &step = feedforward_[k];
        const Vector quu_step = value.quu * step;
        vx_[k] = value.qx + gain.transpose() * (quu_step + value.qu) + value.qux.transpose() * step;
        // Vxx = Qxx + K^T Quu K + K^T Qux + Qux^T K, the middle two terms as the one product K^T (Quu K + Qux).
        Gain quu_gain_qux = value.qux;
        quu_gain_qux.noalias() += value.quu * gain;
        StateMatrix vxx = value.qxx;
        vxx.noalias() += gain.transpose() * quu_gain_qux;
        vxx.noalias() += value.qux.transpose() * gain;
        vxx_[k] = T(0.5) * (vxx + vxx.transpose());
        return true;
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::expectedModel(const Problem &problem)
    {
        // The full step through the linearised dynamics: dx_0 = 0 (xs_[0] is the initial state), du_k = k_k + K_k dx_k,
        // dx_{k+1} = fx dx_k + fu du_k + gap_{k+1}; the step alpha scales every dx and du by alpha.
        // fx dx + fu du = [dx_q; 0] + P^T (B_x dx + B_u du) for the bottom rows B_x, B_u (see actionValue).
        const int n = problem.nodes();
        const T dt = problem.dt();
        State dx = State::Zero();
        T g = T(0), h = T(0);
        for (int k = 0; k < n; ++k)
        {
            const Derivatives &d = derivatives_[k];
            const Vector du = feedforward_[k] + gains_[k] * dx;
            const State lxx_dx = d.lxx * dx;
            const Vector lux_dx = d.lux * dx;
            const Vector luu_du = d.luu * du;
            g += d.lx.dot(dx) + d.lu.dot(du);
            h += dx.dot(lxx_dx) + T(2) * du.dot(lux_dx) + du.dot(luu_du);
            const Vector dv = d.fx.template bottomRows<N>() * dx + d.fu.template bottomRows<N>() * du;
            State next = gaps_[k + 1];
            next.template head<N>() += dx.template head<N>() + dt * dv;
            next.template tail<N>() += dv;
            dx = next;
        }
        const State lxx_dx = derivatives_[n].lxx * dx;
        g += derivatives_[n].lx.dot(dx);
        h += dx.dot(lxx_dx);
        g_ = g;
        h_ = h;
    }

    template <class T, int N, class Task>
    T BoxFddp<T, N, Task>::forwardPass(const Problem &problem, const T &alpha)
    {
        const int n = problem.nodes();
        const Vector &lower = problem.getControlLowerBound();
        const Vector &upper = problem.getControlUpperBound();
        const T remaining = T(1) - alpha;
        T cost = T(0);
        State next;
        xs_try_[0] = xs_[0];
        for (int k = 0; k < n; ++k)
        {
            const State dx = xs_try_[k] - xs_[k];
            const Vector u = us_[k] + alpha * feedforward_[k] + gains_[k] * dx;
            us_try_[k] = u.cwiseMax(lower).cwiseMin(upper);
            cost += problem.runningCostAndIntegrate(xs_try_[k], us_try_[k], next);
            // The gap left open: (1 - alpha) of the current one.
            xs_try_[k + 1] = next - remaining * gaps_[k + 1];
            if (!xs_try_[k + 1].allFinite())
            {
                return std::numeric_limits<T>::infinity();
            }
        }
        cost += problem.terminalCost(xs_try_[n]);
        return std::isfinite(cost) ? cost : std::numeric_limits<T>::infinity();
    }

    template <class T, int N, class Task>
    bool BoxFddp<T, N, Task>::lineSearch(const Problem &problem, Result &result)
    {
        T alpha = T(1);
        for (int i = 0; i < options_.line_search_steps; ++i, alpha *= options_.step_reduction)
        {
            const T cost_try = forwardPass(problem, alpha);
            ++result.timings.rollout_count;
            if (accepts(cost_try, alpha))
            {
                takeStep(cost_try, alpha);
                return true;
            }
        }
        return false;
    }

    template <class T, int N, class Task>
    bool BoxFddp<T, N, Task>::accepts(const T &cost_try, const T &alpha) const
    {
        if (!std::isfinite(cost_try))
        {
            return false;
        }
        const T expected = -(alpha * g_ + T(0.5) * alpha * alpha * h_);  // the decrease the model expects
        const T actual = cost_ - cost_try;
        if (expected >= T(0))
        {
            return actual >= options_.armijo * expected;
        }
        // Closing gaps may raise the cost: a rise up to infeasible_increase times the expected one is accepted.
        return !feasible_ && actual >= options_.infeasible_increase * expected;
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::takeStep(const T &cost_try, const T &alpha)
    {
        xs_.swap(xs_try_);
        us_.swap(us_try_);
        cost_ = cost_try;
        // The rollout left (1 - alpha) of each gap open: a full step closes every gap exactly.
        const T remaining = T(1) - alpha;
        for (State &gap : gaps_)
        {
            gap *= remaining;
        }
        feasible_ = largestGap() <= options_.feasibility_tolerance;
        derivatives_current_ = false;
        if (alpha == T(1))
        {
            decreaseRegularisation();
        }
    }

    template <class T, int N, class Task>
    T BoxFddp<T, N, Task>::largestGap() const
    {
        T largest = T(0);
        for (const State &gap : gaps_)
        {
            const T g = gap.cwiseAbs().maxCoeff();
            if (!(g <= largest))
            {
                largest = g;  // a NaN is kept: it compares false with everything
            }
        }
        return largest;
    }

    template <class T, int N, class Task>
    bool BoxFddp<T, N, Task>::increaseRegularisation()
    {
        mu_ = std::max(mu_ * options_.regularisation_factor, options_.min_regularisation);
        return mu_ <= options_.max_regularisation;
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::decreaseRegularisation()
    {
        mu_ = std::max(mu_ / options_.regularisation_factor, options_.min_regularisation);
    }

    template <class T, int N, class Task>
    void BoxFddp<T, N, Task>::finish(Result &result) const
    {
        result.xs = xs_;
        result.us = us_;
        result.cost = cost_;
        result.gap = largestGap();
        result.feasible = feasible_;
        result.expected_decrease = -g_;
        result.regularisation = mu_;
    }

    template <class T, int N, class Task>
    BoxFddpResult<T, N> solveBoxFddp(const ManipulatorShootingProblem<T, N, Task> &problem, const BoxFddpOptions<T> &options)
    {
        BoxFddp<T, N, Task> solver(options);
        return solver.solve(problem);
    }

    template <class T, int N, class Task>
    BoxFddpResult<T, N> solveBoxFddp(const ManipulatorShootingProblem<T, N, Task> &problem,
                                     const std::vector<typename ManipulatorShootingProblem<T, N, Task>::State> &xs,
                                     const std::vector<typename ManipulatorShootingProblem<T, N, Task>::Vector> &us, const BoxFddpOptions<T> &options)
    {
        BoxFddp<T, N, Task> solver(options);
        return solver.solve(problem, xs, us);
    }

}  // namespace gafro
