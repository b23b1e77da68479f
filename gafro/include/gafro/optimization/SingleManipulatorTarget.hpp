// Costs that bring a primitive carried by the end effector onto a target primitive.
#pragma once

#include <gafro/algebra/cga/Circle.hpp>
#include <gafro/algebra/cga/Line.hpp>
#include <gafro/algebra/cga/Plane.hpp>
#include <gafro/algebra/cga/PointPair.hpp>
#include <gafro/algebra/cga/Sphere.hpp>
#include <gafro/optimization/LeastSquaresCost.hpp>
#include <gafro/robot/Manipulator.hxx>
#include <type_traits>

namespace gafro
{
    /// A tool primitive, given in the end-effector frame and moved by the forward kinematics, brought onto a
    /// target primitive in the base frame. Each pair's residual is a Euclidean quantity that is zero exactly
    /// when the incidence holds:
    ///
    /// | Tool  | Target    | residual                                             | size |
    /// |-------|-----------|------------------------------------------------------|------|
    /// | Point | Point     | p - x (metres)                                       | 3    |
    /// | Point | Line      | p's offset from the line, (1 - d d^T)(p - a)         | 3    |
    /// | Point | PointPair | p - (the nearer of the two points)                   | 3    |
    /// | Point | Circle    | (height above the circle's plane, in-plane distance from the centre - radius) | 2 |
    /// | Point | Plane     | signed distance n.p - delta                          | 1    |
    /// | Point | Sphere    | signed distance |p - c| - r                          | 1    |
    /// | Line  | Point     | the point's offset from the tool line                | 3    |
    /// | Line  | Line      | (d - d*, m - m*): unit directions and moments (oriented lines coincide) | 6 |
    /// | Plane | Plane     | (n - n*, delta - delta*): oriented planes coincide   | 4    |
    /// | Line  | Plane     | (n.d, n.a - delta): the line lies in the plane       | 2    |
    ///
    /// Jacobians are analytic: a point moves with the spatial twist (w, v) of each joint as v + w x p, a
    /// direction as w x d.
    namespace detail
    {
        /// The residual size of a tool/target pair, 0 for an unsupported pair.
        template <class T, class Tool, class Target>
        struct TargetResidual
        {
            template <template <class> class A, template <class> class B>
            static constexpr bool is = std::is_same_v<Tool, A<T>> && std::is_same_v<Target, B<T>>;

            static constexpr int size()
            {
                if constexpr (is<Point, Point> || is<Point, Line> || is<Point, PointPair> || is<Line, Point>)
                {
                    return 3;
                }
                else if constexpr (is<Point, Circle> || is<Line, Plane>)
                {
                    return 2;
                }
                else if constexpr (is<Point, Plane> || is<Point, Sphere>)
                {
                    return 1;
                }
                else if constexpr (is<Line, Line>)
                {
                    return 6;
                }
                else if constexpr (is<Plane, Plane>)
                {
                    return 4;
                }
                else
                {
                    return 0;
                }
            }
        };

        /// Selects the residual function of a tool/target pair by overload.
        template <class Tool, class Target>
        struct ToolOnTarget
        {};
    }  // namespace detail

    template <class T, int N, class Tool, class Target>
    class SingleManipulatorTarget
      : public LeastSquaresCost<SingleManipulatorTarget<T, N, Tool, Target>, T, N, detail::TargetResidual<T, Tool, Target>::size()>
    {
      public:
        static constexpr int residual_size = detail::TargetResidual<T, Tool, Target>::size();
        static_assert(residual_size > 0, "SingleManipulatorTarget: this pair of tool and target primitives has no residual; see the table "
                                         "in SingleManipulatorTarget.hpp for the supported pairs");

        using Vector = Eigen::Matrix<T, N, 1>;
        using Residual = Eigen::Matrix<T, residual_size, 1>;
        using Jacobian = Eigen::Matrix<T, residual_size, N>;
        using Vector3 = Eigen::Matrix<T, 3, 1>;

        SingleManipulatorTarget(const Manipulator<T, N> &manipulator, const Tool &tool, const Target &target);

        [[nodiscard]] const Manipulator<T, N> &getManipulator() const;

        [[nodiscard]] Residual getError(const Vector &q) const;
        /// getJacobian, getValue, getGradient and getHessian come from LeastSquaresCost.
        void getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const;

      private:
        /// The tool's Euclidean description in the end-effector frame: a point (p) or a line (point a = p,
        /// direction d) or a plane (normal d, a point p on it).
        Vector3 tool_point_, tool_direction_;
        /// The target's: point / line (x, d) / plane (d = n, s = delta) / sphere (x = c, s = r) / circle (x = c,
        /// d = n, s = r) / point pair (x, y).
        Vector3 x_, y_, d_;
        T s_ = T(0);
        const Manipulator<T, N> *manipulator_;

        /// The tool moved by the forward kinematics: its point p and direction d in the base frame, the end
        /// effector's spatial Jacobian g (filled only when a Jacobian is asked for) and the number of joints n.
        struct MovedTool
        {
            Vector3 p;
            Vector3 d;
            const Eigen::Matrix<T, 6, N> &g;
            int n;
        };

        /// The residual at q and, when with_jacobian, its Jacobian: moves the tool, then calls the pair's residual.
        template <bool with_jacobian>
        void evaluate(const Vector &q, Residual &error, Jacobian *jacobian) const;

        /// Calls column(i, dp, dd) for each joint i with the rates of the tool point (dp) and direction (dd).
        template <class Column>
        static void forEachJoint(const MovedTool &tool, const Column &column);

        /// Point onto point: p - x.
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Point<T>, Point<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Point onto point pair: p - (the nearer of x and y).
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Point<T>, PointPair<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Point onto line: the point's offset from the line, (1 - d d^T)(p - x).
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Point<T>, Line<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Point onto circle: (height above the circle's plane, in-plane distance from the centre - radius).
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Point<T>, Circle<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Point onto plane: the signed distance n.p - delta.
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Point<T>, Plane<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Point onto sphere: the signed distance |p - c| - r.
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Point<T>, Sphere<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Line through point: the point's offset from the tool line.
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Line<T>, Point<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Line onto line: (d - d*, m - m*) of unit directions and moments.
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Line<T>, Line<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Plane onto plane: (n - n*, delta - delta*).
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Plane<T>, Plane<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
        /// Line into plane: (n.d, n.a - delta).
        template <bool with_jacobian>
        void residual(detail::ToolOnTarget<Line<T>, Plane<T>>, const MovedTool &tool, Residual &r, Jacobian *jacobian) const;
    };

    /// A residual stacked from two costs with weights: r = (sqrt(w1) r1, sqrt(w2) r2), so that the value
    /// 0.5 |r|^2 is w1 f1 + w2 f2.
    template <class First, class Second>
    class WeightedCostSum
    {
        static_assert(First::residual_size != Eigen::Dynamic && Second::residual_size != Eigen::Dynamic,
                      "WeightedCostSum stacks residuals of compile-time sizes (a JointPostureCost of a run-time-size manipulator has none)");

      public:
        static constexpr int residual_size = First::residual_size + Second::residual_size;
        using Vector = typename First::Vector;
        using Scalar = typename Vector::Scalar;
        static constexpr int dof = Vector::RowsAtCompileTime;
        using Residual = Eigen::Matrix<Scalar, residual_size, 1>;
        using Jacobian = Eigen::Matrix<Scalar, residual_size, dof>;

        WeightedCostSum(First first, const Scalar &first_weight, Second second, const Scalar &second_weight);

        const auto &getManipulator() const
        {
            return first_.getManipulator();
        }

        [[nodiscard]] Residual getError(const Vector &q) const;
        void getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const;

      private:
        First first_;
        Second second_;
        Scalar w1_, w2_;
    };

    /// The posture cost r = q - q_reference, for redundancy resolution beside a task cost.
    template <class T, int N>
    class JointPostureCost
    {
      public:
        static constexpr int residual_size = N;
        using Vector = Eigen::Matrix<T, N, 1>;
        using Residual = Vector;
        using Jacobian = Eigen::Matrix<T, N, N>;

        JointPostureCost(const Manipulator<T, N> &manipulator, const Vector &reference);

        [[nodiscard]] const Manipulator<T, N> &getManipulator() const;
        [[nodiscard]] Residual getError(const Vector &q) const;
        void getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const;

      private:
        const Manipulator<T, N> *manipulator_;
        Vector reference_;
    };

}  // namespace gafro
