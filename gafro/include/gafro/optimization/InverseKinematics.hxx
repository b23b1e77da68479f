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
        /// their time. Written out because it is measured faster than Eigen's on the Panda's systems
        /// (gafro/benchmark/linear_solve_benchmark.cpp: 146-151 ns, Eigen's LLT 174-185 ns, LDLT 196-208 ns).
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

        /// How a trial step ends: rejected (the damping grew; try again), accepted, or ended (the start's result is final).
        enum class StepOutcome
        {
            rejected,
            accepted,
            ended
        };

        /// One start of the bounded Levenberg-Marquardt iteration: the problem, the iterate (result.q) with its
        /// residual r and Jacobian j, the damping, and the work arrays, sized once per start (for a run-time size
        /// the iterations then allocate no more).
        template <class T, int N, class Cost>
        struct LevenbergMarquardtStart
        {
            using Vector = Eigen::Matrix<T, N, 1>;
            using Matrix = Eigen::Matrix<T, N, N>;

            LevenbergMarquardtStart(const Cost &c, const Vector &lower_limits, const Vector &upper_limits, const InverseKinematicsOptions<T> &o,
                                    int size);

            /// Evaluates the start q; false (the result invalid) when its residual or Jacobian is not finite.
            bool evaluateStart(const Vector &q);
            /// Whether 0.5 |r|^2 is above 0.5 far_residual^2, with another start following or not.
            [[nodiscard]] bool farFromTarget() const;
            /// Whether |r| is within the tolerance.
            [[nodiscard]] bool withinTolerance() const;
            /// The progress test at the end of each window: true when a far start has not halved the cost over it.
            bool madeNoProgress(bool far);
            /// Gradient J^T r, Gauss-Newton Hessian J^T J, and which joints are free (not held at a limit).
            void linearise();
            /// One trial: the damped step within the box, the candidate's residual, acceptance or more damping.
            StepOutcome tryStep(bool far);
            /// damped = the Hessian with Levenberg damping on its diagonal.
            void dampHessian();
            /// The step on the free joints within the box; false when the damped system does not factor.
            bool solveStepInBox();
            /// Solves the damped system for the joints not active, the active ones keeping their step; false when it does not factor.
            bool solveActiveSystem();
            /// Shortens the step to max_step, then fixes at its limit each joint the step takes out of the box; whether any was.
            bool clampStepToBox();
            /// Takes the candidate (its residual's value candidate_value); ended when its Jacobian is not finite or the cost is flat.
            StepOutcome accept(const T &candidate_value);
            /// Nielsen's damping update from the gain ratio of the actual to the predicted decrease.
            void updateDamping(const T &candidate_value);
            /// Raises the damping after a rejected candidate; ended (stalled) when it passes its bound.
            StepOutcome reject(bool far);
            /// Marks the result invalid input (residual infinity) and ends the start.
            StepOutcome endInvalid();
            /// The result after the last iteration: converged when within the tolerance, and its residual |r|.
            void finish();

            const Cost &cost;
            const Vector &lower;
            const Vector &upper;
            const InverseKinematicsOptions<T> &options;
            const int n;
            InverseKinematicsResult<T, N> result;
            typename Cost::Residual r;
            typename Cost::Jacobian j;
            T value = T(0);
            T damping;
            T growth = T(2);  // Nielsen: the damping grows by 2, 4, 8, ... over consecutive rejections
            const T regularisation = T(Tolerance<T>::regularisation());
            T window_value = T(0);
            Vector gradient, step, rhs, candidate;
            Matrix hessian, damped, system;
            Eigen::Matrix<bool, N, 1> free, active;
            CholeskyWorkspace<T, N> cholesky;
            typename Cost::Residual rc;
            typename Cost::Jacobian jc;
        };

        template <class T, int N, class Cost>
        LevenbergMarquardtStart<T, N, Cost>::LevenbergMarquardtStart(const Cost &c, const Vector &lower_limits, const Vector &upper_limits,
                                                                     const InverseKinematicsOptions<T> &o, int size)
          : cost(c), lower(lower_limits), upper(upper_limits), options(o), n(size), damping(o.initial_damping), gradient(size), step(size), rhs(size),
            candidate(size), hessian(size, size), damped(size, size), system(size, size), free(size), active(size), cholesky(size)
        {}

        template <class T, int N, class Cost>
        bool LevenbergMarquardtStart<T, N, Cost>::evaluateStart(const Vector &q)
        {
            result.q = q;
            cost.getErrorAndJacobian(result.q, r, j);
            if (!r.allFinite() || !j.allFinite())
            {
                endInvalid();
                return false;
            }
            value = r.squaredNorm();
            result.status = InverseKinematicsStatus::iteration_limit;
            window_value = value;
            return true;
        }

        template <class T, int N, class Cost>
        bool LevenbergMarquardtStart<T, N, Cost>::farFromTarget() const
        {
            return valueOf(value) > valueOf(T(options.far_residual * options.far_residual));
        }

        template <class T, int N, class Cost>
        bool LevenbergMarquardtStart<T, N, Cost>::withinTolerance() const
        {
            using std::sqrt;
            return valueOf(T(sqrt(value))) <= valueOf(options.tolerance);
        }

        template <class T, int N, class Cost>
        bool LevenbergMarquardtStart<T, N, Cost>::madeNoProgress(bool far)
        {
            if (options.progress_window > 0 && result.iterations > 0 && result.iterations % options.progress_window == 0)
            {
                if (far && valueOf(value) > valueOf(T(T(0.5) * window_value)))
                {
                    return true;
                }
                window_value = value;
            }
            return false;
        }

        template <class T, int N, class Cost>
        void LevenbergMarquardtStart<T, N, Cost>::linearise()
        {
            gradient.noalias() = j.transpose() * r;
            hessian.noalias() = j.transpose() * j;
            // Joints held at a limit: their descent direction -gradient points out of the box.
            for (int i = 0; i < n; ++i)
            {
                const bool at_lower = valueOf(T(result.q(i) - lower(i))) <= valueOf(regularisation) && valueOf(gradient(i)) > 0;
                const bool at_upper = valueOf(T(upper(i) - result.q(i))) <= valueOf(regularisation) && valueOf(gradient(i)) < 0;
                free(i) = !(at_lower || at_upper);
            }
        }

        template <class T, int N, class Cost>
        StepOutcome LevenbergMarquardtStart<T, N, Cost>::tryStep(bool far)
        {
            dampHessian();
            if (!solveStepInBox())
            {
                return endInvalid();
            }
            candidate = (result.q + step).cwiseMax(lower).cwiseMin(upper);
            // Residual and Jacobian together: most steps are accepted, and one kinematics pass serves both.
            cost.getErrorAndJacobian(candidate, rc, jc);
            const T candidate_value = rc.squaredNorm();
            if (rc.allFinite() && valueOf(candidate_value) < valueOf(value))
            {
                return accept(candidate_value);
            }
            return reject(far);
        }

        template <class T, int N, class Cost>
        void LevenbergMarquardtStart<T, N, Cost>::dampHessian()
        {
            // Levenberg damping, uniform over the joints and relative to the Hessian's largest diagonal entry:
            // redundant directions, which the residual hardly sees, are damped like the others, so the
            // steps stay short in joint space (Marquardt's diagonal scaling makes them long there).
            damped = hessian;
            const T largest = hessian.diagonal().maxCoeff();
            for (int i = 0; i < n; ++i)
            {
                damped(i, i) += damping * largest + regularisation;
            }
        }

        template <class T, int N, class Cost>
        bool LevenbergMarquardtStart<T, N, Cost>::solveStepInBox()
        {
            // Damped Gauss-Newton step on the free joints. A joint the step would take out of the box is
            // fixed at its limit and the others are solved again: at most N rounds.
            active = free.unaryExpr([](bool f) { return !f; });
            step.setZero();
            for (int round = 0; round <= n; ++round)
            {
                if (!solveActiveSystem())
                {
                    return false;
                }
                if (!clampStepToBox())
                {
                    break;
                }
            }
            return true;
        }

        template <class T, int N, class Cost>
        bool LevenbergMarquardtStart<T, N, Cost>::solveActiveSystem()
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
            if (!choleskySolveInPlace(system, rhs, cholesky))
            {
                return false;
            }
            step = rhs;
            return true;
        }

        template <class T, int N, class Cost>
        bool LevenbergMarquardtStart<T, N, Cost>::clampStepToBox()
        {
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
            return clamped;
        }

        template <class T, int N, class Cost>
        StepOutcome LevenbergMarquardtStart<T, N, Cost>::accept(const T &candidate_value)
        {
            using std::sqrt;
            if (!jc.allFinite())
            {
                return endInvalid();
            }
            updateDamping(candidate_value);
            growth = T(2);
            result.q = candidate;
            r.swap(rc);
            j.swap(jc);
            // Far from the target a step that barely decreases the cost is at a minimum above the tolerance
            // (an unreachable target): min_relative_decrease_far there, min_relative_decrease near it.
            const bool far_now = farFromTarget();
            const T flat_fraction = far_now ? options.min_relative_decrease_far : options.min_relative_decrease;
            const bool flat = valueOf(T(value - candidate_value)) < valueOf(T(flat_fraction * value));
            value = candidate_value;
            if (flat && valueOf(T(sqrt(value))) > valueOf(options.tolerance))
            {
                result.status = InverseKinematicsStatus::stalled;
                ++result.iterations;
                result.residual = sqrt(value);
                return StepOutcome::ended;
            }
            return StepOutcome::accepted;
        }

        template <class T, int N, class Cost>
        void LevenbergMarquardtStart<T, N, Cost>::updateDamping(const T &candidate_value)
        {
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
        }

        template <class T, int N, class Cost>
        StepOutcome LevenbergMarquardtStart<T, N, Cost>::reject(bool far)
        {
            using std::sqrt;
            damping *= growth;
            growth *= T(2);
            if (valueOf(damping) > valueOf(far ? options.max_damping_far : options.max_damping))
            {
                result.status = InverseKinematicsStatus::stalled;
                result.residual = sqrt(value);
                return StepOutcome::ended;
            }
            return StepOutcome::rejected;
        }

        template <class T, int N, class Cost>
        StepOutcome LevenbergMarquardtStart<T, N, Cost>::endInvalid()
        {
            result.status = InverseKinematicsStatus::invalid_input;
            result.residual = std::numeric_limits<T>::infinity();
            return StepOutcome::ended;
        }

        template <class T, int N, class Cost>
        void LevenbergMarquardtStart<T, N, Cost>::finish()
        {
            using std::sqrt;
            if (withinTolerance())
            {
                result.status = InverseKinematicsStatus::converged;
            }
            result.residual = sqrt(value);
        }

        /// One start of the solver from start within [lower, upper]: iterations of linearisation and trial steps
        /// until convergence, a stall, invalid input or max_iterations.
        template <class T, int N, class Cost>
        InverseKinematicsResult<T, N> solveFrom(const Cost &cost, const Eigen::Matrix<T, N, 1> &start, const Eigen::Matrix<T, N, 1> &lower,
                                                const Eigen::Matrix<T, N, 1> &upper, const InverseKinematicsOptions<T> &options,
                                                bool another_start_follows)
        {
            LevenbergMarquardtStart<T, N, Cost> s(cost, lower, upper, options, static_cast<int>(start.size()));
            if (!s.evaluateStart(start))
            {
                return std::move(s.result);
            }
            for (s.result.iterations = 0; s.result.iterations < options.max_iterations; ++s.result.iterations)
            {
                // Giving up early pays only when another start follows; the last start runs to its end.
                const bool far = another_start_follows && s.farFromTarget();
                if (s.madeNoProgress(far))
                {
                    s.result.status = InverseKinematicsStatus::stalled;
                    break;
                }
                if (s.withinTolerance())
                {
                    s.result.status = InverseKinematicsStatus::converged;
                    break;
                }
                s.linearise();
                StepOutcome outcome = StepOutcome::rejected;
                while (outcome == StepOutcome::rejected)
                {
                    outcome = s.tryStep(far);
                }
                if (outcome == StepOutcome::ended)
                {
                    return std::move(s.result);
                }
            }
            s.finish();
            return std::move(s.result);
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
