#pragma once

#include <cmath>
#include <gafro/optimization/InverseKinematics.hpp>
#include <gafro/optimization/SingleManipulatorTarget.hxx>
#include <random>
#include <stdexcept>
#include <string>

namespace gafro
{
    inline const char *toString(InverseKinematicsStatus status)
    {
        switch (status)
        {
            case InverseKinematicsStatus::converged:
                return "converged";
            case InverseKinematicsStatus::iteration_limit:
                return "iteration limit";
            case InverseKinematicsStatus::stalled:
                return "stalled";
            case InverseKinematicsStatus::invalid_input:
                return "invalid input";
        }
        return "unknown";
    }

    namespace detail
    {
        /// Solves a x = b for a symmetric positive-definite a by the root-free Cholesky factorisation
        /// a = L D L^T, in place (a's upper triangle becomes L^T, b the solution); false when a pivot is not
        /// positive. Fixed-size loops that the compiler unrolls, the rows of L read along their storage (a is
        /// symmetric: L(i, k) is kept in a(k, i)), no square root and one division per pivot, whose reciprocal
        /// the solves multiply by: the dependency chains of these small systems, not their arithmetic, set
        /// their time.
        template <class T, int N>
        struct CholeskyWorkspace
        {
            explicit CholeskyWorkspace(int n) : diagonal(n), reciprocal(n), scaled(n)
            {}
            Eigen::Matrix<T, N, 1> diagonal, reciprocal;  // D and 1 / D
            Eigen::Matrix<T, N, 1> scaled;                // L(j, k) D(k) of the current row j
        };

        template <class T, int N>
        bool choleskySolveInPlace(Eigen::Matrix<T, N, N> &a, Eigen::Matrix<T, N, 1> &b, CholeskyWorkspace<T, N> &workspace)
        {
            const int n = static_cast<int>(b.size());
            auto &diagonal = workspace.diagonal, &reciprocal = workspace.reciprocal, &scaled = workspace.scaled;
            for (int j = 0; j < n; ++j)
            {
                // Row j of L is kept in column j of a, above the diagonal: a(k, j) = L(j, k).
                T d = a(j, j);
                for (int k = 0; k < j; ++k)
                {
                    scaled(k) = a(k, j) * diagonal(k);
                    d -= a(k, j) * scaled(k);
                }
                if (!(valueOf(d) > 0))
                {
                    return false;
                }
                const T r = T(1) / d;
                diagonal(j) = d;
                reciprocal(j) = r;
                for (int i = j + 1; i < n; ++i)
                {
                    T s = a(j, i);
                    for (int k = 0; k < j; ++k)
                    {
                        s -= a(k, i) * scaled(k);
                    }
                    a(j, i) = s * r;
                }
            }
            // L y = b, D z = y, L^T x = z.
            for (int i = 0; i < n; ++i)
            {
                T s = b(i);
                for (int k = 0; k < i; ++k)
                {
                    s -= a(k, i) * b(k);
                }
                b(i) = s;
            }
            for (int i = n - 1; i >= 0; --i)
            {
                T s = b(i) * reciprocal(i);
                for (int k = i + 1; k < n; ++k)
                {
                    s -= a(i, k) * b(k);
                }
                b(i) = s;
            }
            return true;
        }

        template <class T, int N, class Cost>
        InverseKinematicsResult<T, N> solveFrom(const Cost &cost, const Eigen::Matrix<T, N, 1> &start, const Eigen::Matrix<T, N, 1> &lower,
                                                const Eigen::Matrix<T, N, 1> &upper, const InverseKinematicsOptions<T> &options,
                                                bool another_start_follows)
        {
            using std::isfinite;
            using std::sqrt;
            using Vector = Eigen::Matrix<T, N, 1>;
            using Matrix = Eigen::Matrix<T, N, N>;
            const int n = static_cast<int>(start.size());
            InverseKinematicsResult<T, N> result;
            result.q = start;
            typename Cost::Residual r;
            typename Cost::Jacobian j;
            cost.getErrorAndJacobian(result.q, r, j);
            if (!r.allFinite() || !j.allFinite())
            {
                result.status = InverseKinematicsStatus::invalid_input;
                result.residual = std::numeric_limits<T>::infinity();
                return result;
            }
            T value = r.squaredNorm();
            T damping = options.initial_damping;
            T growth = T(2);  // Nielsen: the damping grows by 2, 4, 8, ... over consecutive rejections
            const T regularisation = T(Tolerance<T>::regularisation());
            result.status = InverseKinematicsStatus::iteration_limit;
            T window_value = value;
            // The work arrays, sized once per start (for a run-time size the iterations then allocate no more).
            Vector gradient(n), step(n), rhs(n), candidate(n);
            Matrix hessian(n, n), damped(n, n), system(n, n);
            Eigen::Matrix<bool, N, 1> free(n), active(n);
            CholeskyWorkspace<T, N> cholesky(n);
            typename Cost::Residual rc;
            typename Cost::Jacobian jc;
            for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations)
            {
                // Giving up early pays only when another start follows; the last start runs to its end.
                const bool far = another_start_follows && valueOf(value) > valueOf(T(options.far_residual * options.far_residual));
                if (options.progress_window > 0 && result.iterations > 0 && result.iterations % options.progress_window == 0)
                {
                    if (far && valueOf(value) > valueOf(T(T(0.5) * window_value)))
                    {
                        result.status = InverseKinematicsStatus::stalled;
                        break;
                    }
                    window_value = value;
                }
                if (valueOf(T(sqrt(value))) <= valueOf(options.tolerance))
                {
                    result.status = InverseKinematicsStatus::converged;
                    break;
                }
                gradient.noalias() = j.transpose() * r;
                hessian.noalias() = j.transpose() * j;
                // Joints held at a limit: their descent direction -gradient points out of the box.
                for (int i = 0; i < n; ++i)
                {
                    const bool at_lower = valueOf(T(result.q(i) - lower(i))) <= valueOf(regularisation) && valueOf(gradient(i)) > 0;
                    const bool at_upper = valueOf(T(upper(i) - result.q(i))) <= valueOf(regularisation) && valueOf(gradient(i)) < 0;
                    free(i) = !(at_lower || at_upper);
                }
                bool accepted = false;
                while (!accepted)
                {
                    // Damped Gauss-Newton step on the free joints. A joint the step would take out of the box is
                    // fixed at its limit and the others are solved again: at most N rounds.
                    // Levenberg damping, uniform over the joints and relative to the Hessian's largest diagonal entry:
                    // redundant directions, which the residual hardly sees, are damped like the others, so the
                    // steps stay short in joint space (Marquardt's diagonal scaling makes them long there).
                    damped = hessian;
                    const T largest = hessian.diagonal().maxCoeff();
                    for (int i = 0; i < n; ++i)
                    {
                        damped(i, i) += damping * largest + regularisation;
                    }
                    active = free.unaryExpr([](bool f) { return !f; });
                    step.setZero();
                    bool factored = true;
                    for (int round = 0; round <= n; ++round)
                    {
                        system = damped;
                        // rhs = -gradient - damped (step on the active joints), the step being zero elsewhere.
                        rhs = -gradient;
                        for (int i = 0; i < n; ++i)
                        {
                            if (active(i))
                            {
                                rhs.noalias() -= damped.col(i) * step(i);
                            }
                        }
                        for (int i = 0; i < n; ++i)
                        {
                            if (active(i))
                            {
                                system.row(i).setZero();
                                system.col(i).setZero();
                                system(i, i) = T(1);
                                rhs(i) = step(i);
                            }
                        }
                        // Symmetric positive definite (damped, active rows unit) unless the input holds NaN.
                        factored = choleskySolveInPlace(system, rhs, cholesky);
                        if (!factored)
                        {
                            break;
                        }
                        step = rhs;
                        const T longest = step.cwiseAbs().maxCoeff();
                        if (valueOf(longest) > valueOf(options.max_step))
                        {
                            step *= options.max_step / longest;
                        }
                        bool clamped = false;
                        for (int i = 0; i < n; ++i)
                        {
                            if (!active(i) && valueOf(T(result.q(i) + step(i))) > valueOf(upper(i)))
                            {
                                step(i) = upper(i) - result.q(i);
                                active(i) = clamped = true;
                            }
                            else if (!active(i) && valueOf(T(result.q(i) + step(i))) < valueOf(lower(i)))
                            {
                                step(i) = lower(i) - result.q(i);
                                active(i) = clamped = true;
                            }
                        }
                        if (!clamped)
                        {
                            break;
                        }
                    }
                    if (!factored)
                    {
                        result.status = InverseKinematicsStatus::invalid_input;
                        result.residual = std::numeric_limits<T>::infinity();
                        return result;
                    }
                    candidate = (result.q + step).cwiseMax(lower).cwiseMin(upper);
                    // Residual and Jacobian together: most steps are accepted, and one kinematics pass serves both.
                    cost.getErrorAndJacobian(candidate, rc, jc);
                    const T candidate_value = rc.squaredNorm();
                    if (rc.allFinite() && valueOf(candidate_value) < valueOf(value))
                    {
                        if (!jc.allFinite())
                        {
                            result.status = InverseKinematicsStatus::invalid_input;
                            result.residual = std::numeric_limits<T>::infinity();
                            return result;
                        }
                        // Gain ratio of the actual to the predicted decrease (Nielsen's damping update).
                        T curvature = T(0);  // step^T hessian step, without a temporary
                        for (int i = 0; i < n; ++i)
                        {
                            curvature += step(i) * hessian.col(i).dot(step);
                        }
                        const T predicted = -(T(2) * step.dot(gradient) + curvature);
                        const T rho = valueOf(predicted) > 0 ? T((value - candidate_value) / predicted) : T(1);
                        const T x = T(2) * rho - T(1);
                        damping *= std::max(1.0 / 3.0, double(valueOf(T(T(1) - x * x * x))));
                        damping = std::max(valueOf(damping), valueOf(regularisation));
                        growth = T(2);
                        result.q = candidate;
                        r.swap(rc);
                        j.swap(jc);
                        // Far from the target a step that barely decreases the cost is at a minimum above the tolerance
                        // (an unreachable target): min_relative_decrease_far there, min_relative_decrease near it.
                        const bool far_now = valueOf(value) > valueOf(T(options.far_residual * options.far_residual));
                        const T flat_fraction = far_now ? options.min_relative_decrease_far : options.min_relative_decrease;
                        const bool flat = valueOf(T(value - candidate_value)) < valueOf(T(flat_fraction * value));
                        value = candidate_value;
                        accepted = true;
                        if (flat && valueOf(T(sqrt(value))) > valueOf(options.tolerance))
                        {
                            result.status = InverseKinematicsStatus::stalled;
                            ++result.iterations;
                            result.residual = sqrt(value);
                            return result;
                        }
                    }
                    else
                    {
                        damping *= growth;
                        growth *= T(2);
                        if (valueOf(damping) > valueOf(far ? options.max_damping_far : options.max_damping))
                        {
                            result.status = InverseKinematicsStatus::stalled;
                            result.residual = sqrt(value);
                            return result;
                        }
                    }
                }
            }
            if (valueOf(T(sqrt(value))) <= valueOf(options.tolerance))
            {
                result.status = InverseKinematicsStatus::converged;
            }
            result.residual = sqrt(value);
            return result;
        }

        /// The result for input the solver rejects: status invalid_input, residual infinity, and a q within the
        /// limits (q0 clamped to them; the middle of the ranges, or 0, for entries that are not finite).
        template <class T, int N>
        InverseKinematicsResult<T, N> invalidResult(const Manipulator<T, N> &manipulator, const Eigen::Matrix<T, N, 1> &q0)
        {
            // Every entry point passes here first: a start of the wrong size (possible at run-time size) is an error.
            if (q0.size() != manipulator.dof())
            {
                throw std::invalid_argument("solveInverseKinematics: q0 has size " + std::to_string(q0.size()) + ", expected " +
                                            std::to_string(manipulator.dof()) + " (the joints of the chain to '" + manipulator.getEEJoint() + "')");
            }
            const Eigen::Matrix<T, N, 1> &lower = manipulator.getJointLimitsMin();
            const Eigen::Matrix<T, N, 1> &upper = manipulator.getJointLimitsMax();
            const int n = static_cast<int>(lower.size());
            InverseKinematicsResult<T, N> invalid;
            invalid.status = InverseKinematicsStatus::invalid_input;
            invalid.q = q0.allFinite() ? Eigen::Matrix<T, N, 1>(q0.cwiseMax(lower).cwiseMin(upper)) : Eigen::Matrix<T, N, 1>(T(0.5) * (lower + upper));
            for (int i = 0; i < n; ++i)
            {
                if (!std::isfinite(valueOf(invalid.q(i))))
                {
                    invalid.q(i) = T(0);
                }
            }
            return invalid;
        }
    }  // namespace detail

    template <class T, int N, class Cost>
    InverseKinematicsResult<T, N> solveInverseKinematics(const Manipulator<T, N> &manipulator, const Cost &cost, const Eigen::Matrix<T, N, 1> &q0,
                                                         const InverseKinematicsOptions<T> &options)
    {
        const int n = manipulator.dof();
        InverseKinematicsResult<T, N> invalid = detail::invalidResult(manipulator, q0);
        for (int i = 0; i < n; ++i)
        {
            if (!std::isfinite(valueOf(q0(i))) || valueOf(q0(i)) < valueOf(manipulator.getJointLimitsMin()(i)) ||
                valueOf(q0(i)) > valueOf(manipulator.getJointLimitsMax()(i)))
            {
                invalid.status = InverseKinematicsStatus::invalid_input;
                return invalid;
            }
        }
        if (!(valueOf(options.joint_limit_margin) >= 0) || !std::isfinite(valueOf(options.joint_limit_margin)))
        {
            throw std::invalid_argument("solveInverseKinematics: joint_limit_margin must be a finite number >= 0, got " +
                                        std::to_string(double(valueOf(options.joint_limit_margin))));
        }
        // The box the solver keeps to: the limits moved inwards by the margin (a range narrower than twice the
        // margin shrinks to its middle). The start is clamped into it.
        Eigen::Matrix<T, N, 1> lower = manipulator.getJointLimitsMin();
        Eigen::Matrix<T, N, 1> upper = manipulator.getJointLimitsMax();
        for (int i = 0; i < n && valueOf(options.joint_limit_margin) > 0; ++i)
        {
            const T width = upper(i) - lower(i);
            const T inset = valueOf(width) > valueOf(T(2 * options.joint_limit_margin)) ? T(options.joint_limit_margin) : T(T(0.5) * width);
            lower(i) += inset;
            upper(i) -= inset;
        }
        const Eigen::Matrix<T, N, 1> start = q0.cwiseMax(lower).cwiseMin(upper);
        InverseKinematicsResult<T, N> best = detail::solveFrom<T, N>(cost, start, lower, upper, options, options.restarts > 0);
        std::mt19937_64 generator(options.seed);
        Eigen::Matrix<T, N, 1> middle = start;  // a joint without finite limits keeps its start
        for (int i = 0; i < n; ++i)
        {
            if (std::isfinite(valueOf(lower(i))) && std::isfinite(valueOf(upper(i))))
            {
                middle(i) = T(0.5) * (lower(i) + upper(i));
            }
        }
        int iterations = best.iterations;
        for (int restart = 1; restart <= options.restarts && !best.converged(); ++restart)
        {
            // The middle of the joint ranges first: the configuration farthest from every limit.
            const Eigen::Matrix<T, N, 1> next =
              restart == 1 ? middle : Eigen::Matrix<T, N, 1>(manipulator.getRandomConfiguration(generator).cwiseMax(lower).cwiseMin(upper));
            InverseKinematicsResult<T, N> attempt = detail::solveFrom<T, N>(cost, next, lower, upper, options, restart < options.restarts);
            iterations += attempt.iterations;
            attempt.restarts = restart;
            if (attempt.converged() || best.status == InverseKinematicsStatus::invalid_input || valueOf(attempt.residual) < valueOf(best.residual))
            {
                best = attempt;
            }
        }
        best.iterations = iterations;
        if (best.status == InverseKinematicsStatus::invalid_input)
        {
            invalid.iterations = iterations;
            return invalid;
        }
        return best;
    }

    template <class T, int N>
    InverseKinematicsResult<T, N> solveInverseKinematics(const Manipulator<T, N> &manipulator, const Motor<T> &target, const Eigen::Matrix<T, N, 1> &q0,
                                                         const InverseKinematicsOptions<T> &options)
    {
        using std::abs;
        const auto &m = target.vector();
        const T n2 = m.template head<4>().squaredNorm();
        // The e123i part of M ~M, 2 (-e23 e1i + e13 e2i - e12 e3i + s e123i), vanishes for motions; it grows with
        // the translation under rounding, hence the scale.
        const T e123i = T(2) * (-m(3) * m(4) + m(2) * m(5) - m(1) * m(6) + m(0) * m(7));
        const double scale = valueOf(n2) * std::max(1.0, double(valueOf(T(m.template tail<4>().norm()))));
        if (!m.allFinite() || !(valueOf(n2) > 0) || abs(double(valueOf(e123i))) > double(Tolerance<T>::degenerate()) * scale)
        {
            return detail::invalidResult(manipulator, q0);
        }
        return solveInverseKinematics(manipulator, SingleManipulatorMotorCost<T, N>(manipulator, target.projected()), q0, options);
    }

}  // namespace gafro
