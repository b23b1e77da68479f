#pragma once

#include <cmath>
#include <gafro/algebra/cga/Incidence.hxx>
#include <gafro/optimization/SingleManipulatorTarget.hpp>

namespace gafro
{
    template <class T, int N, class Tool, class Target>
    SingleManipulatorTarget<T, N, Tool, Target>::SingleManipulatorTarget(const Manipulator<T, N> &manipulator, const Tool &tool,
                                                                        const Target &target)
      : tool_point_(Vector3::Zero()), tool_direction_(Vector3::Zero()), x_(Vector3::Zero()), y_(Vector3::Zero()), d_(Vector3::Zero()),
        manipulator_(&manipulator)
    {
        if constexpr (std::is_same_v<Tool, Point<T>>)
        {
            tool_point_ = tool.getEuclideanPoint();
        }
        else if constexpr (std::is_same_v<Tool, Line<T>>)
        {
            tool_point_ = tool.getClosestPointToOrigin();
            tool_direction_ = tool.getDirection();
        }
        else if constexpr (std::is_same_v<Tool, Plane<T>>)
        {
            tool_direction_ = tool.getNormal();
            tool_point_ = tool_direction_ * tool.getDistance();
        }
        if constexpr (std::is_same_v<Target, Point<T>>)
        {
            x_ = target.getEuclideanPoint();
        }
        else if constexpr (std::is_same_v<Target, Line<T>>)
        {
            x_ = target.getClosestPointToOrigin();
            d_ = target.getDirection();
        }
        else if constexpr (std::is_same_v<Target, PointPair<T>>)
        {
            const auto [a, b] = target.getPoints();
            x_ = a.getEuclideanPoint();
            y_ = b.getEuclideanPoint();
        }
        else if constexpr (std::is_same_v<Target, Circle<T>>)
        {
            x_ = target.getCenter();
            d_ = target.getPlane().getNormal();
            s_ = target.getRadius();
        }
        else if constexpr (std::is_same_v<Target, Plane<T>>)
        {
            d_ = target.getNormal();
            s_ = target.getDistance();
        }
        else if constexpr (std::is_same_v<Target, Sphere<T>>)
        {
            x_ = target.getCenter();
            s_ = target.getRadius();
        }
    }

    template <class T, int N, class Tool, class Target>
    const Manipulator<T, N> &SingleManipulatorTarget<T, N, Tool, Target>::getManipulator() const
    {
        return *manipulator_;
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::evaluate(const Vector &q, Residual &r, Jacobian *jacobian) const
    {
        Motor<T> m;
        Eigen::Matrix<T, 6, N> g;
        if constexpr (with_jacobian && N == Eigen::Dynamic)
        {
            jacobian->resize(Residual::RowsAtCompileTime, q.size());
        }
        if constexpr (with_jacobian)
        {
            g = manipulator_->getJacobian(q, ReferenceFrame::world, &m);
        }
        else
        {
            m = manipulator_->getEEMotor(q);
        }
        const Eigen::Matrix<T, 3, 3> rotation = m.getRotor().toRotationMatrix();
        const MovedTool tool{ rotation * tool_point_ + m.getTranslation(), rotation * tool_direction_, g, manipulator_->dof() };
        residual<with_jacobian>(detail::ToolOnTarget<Tool, Target>(), tool, r, jacobian);
    }

    template <class T, int N, class Tool, class Target>
    template <class Column>
    void SingleManipulatorTarget<T, N, Tool, Target>::forEachJoint(const MovedTool &tool, const Column &column)
    {
        for (int i = 0; i < tool.n; ++i)
        {
            const Vector3 w = ScrewLayout<T>::angular(tool.g.col(i));
            const Vector3 v = ScrewLayout<T>::linear(tool.g.col(i));
            Vector3 dp, dd;
            dp = v + w.cross(tool.p);
            dd = w.cross(tool.d);
            column(i, dp, dd);
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Point<T>, Point<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        r = tool.p - x_;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &) { jacobian->col(i) = dp; });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Point<T>, PointPair<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        const Vector3 &p = tool.p;
        Vector3 nearest = x_;
        if ((p - y_).squaredNorm() < (p - x_).squaredNorm())
        {
            nearest = y_;
        }
        r = p - nearest;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &) { jacobian->col(i) = dp; });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Point<T>, Line<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        const Eigen::Matrix<T, 3, 3> identity = Eigen::Matrix<T, 3, 3>::Identity();
        const Eigen::Matrix<T, 3, 3> projector = identity - d_ * d_.transpose();
        r = projector * (tool.p - x_);
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &) { jacobian->col(i) = projector * dp; });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Point<T>, Circle<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        using std::sqrt;
        const Vector3 offset = tool.p - x_;
        const Vector3 in_plane = offset - d_ * d_.dot(offset);
        const T radial = sqrt(in_plane.squaredNorm());
        r << d_.dot(offset), radial - s_;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &) {
                const Vector3 in_plane_rate = dp - d_ * d_.dot(dp);
                (*jacobian)(0, i) = d_.dot(dp);
                (*jacobian)(1, i) = valueOf(radial) > 0 ? T(in_plane.dot(in_plane_rate) / radial) : T(0);
            });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Point<T>, Plane<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        r(0) = d_.dot(tool.p) - s_;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &) { (*jacobian)(0, i) = d_.dot(dp); });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Point<T>, Sphere<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        using std::sqrt;
        const Vector3 offset = tool.p - x_;
        const T distance = sqrt(offset.squaredNorm());
        r(0) = distance - s_;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &) {
                (*jacobian)(0, i) = valueOf(distance) > 0 ? T(offset.dot(dp) / distance) : T(0);
            });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Line<T>, Point<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        const Vector3 &d = tool.d;
        const Vector3 offset = x_ - tool.p;
        const Eigen::Matrix<T, 3, 3> identity = Eigen::Matrix<T, 3, 3>::Identity();
        const Eigen::Matrix<T, 3, 3> projector = identity - d * d.transpose();
        r = projector * offset;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &dd) {
                jacobian->col(i) = -projector * dp - (dd * d.transpose() + d * dd.transpose()) * offset;
            });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Line<T>, Line<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        const Vector3 &p = tool.p;
        const Vector3 &d = tool.d;
        r.template head<3>() = d - d_;
        r.template tail<3>() = p.cross(d) - x_.cross(d_);
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &dd) {
                jacobian->col(i).template head<3>() = dd;
                jacobian->col(i).template tail<3>() = dp.cross(d) + p.cross(dd);
            });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Plane<T>, Plane<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        const Vector3 &p = tool.p;
        const Vector3 &d = tool.d;
        r.template head<3>() = d - d_;
        r(3) = d.dot(p) - s_;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &dd) {
                jacobian->col(i).template head<3>() = dd;
                (*jacobian)(3, i) = dd.dot(p) + d.dot(dp);
            });
        }
    }

    template <class T, int N, class Tool, class Target>
    template <bool with_jacobian>
    void SingleManipulatorTarget<T, N, Tool, Target>::residual(detail::ToolOnTarget<Line<T>, Plane<T>>, const MovedTool &tool, Residual &r,
                                                               Jacobian *jacobian) const
    {
        r << d_.dot(tool.d), d_.dot(tool.p) - s_;
        if constexpr (with_jacobian)
        {
            forEachJoint(tool, [&](int i, const Vector3 &dp, const Vector3 &dd) {
                (*jacobian)(0, i) = d_.dot(dd);
                (*jacobian)(1, i) = d_.dot(dp);
            });
        }
    }

    template <class T, int N, class Tool, class Target>
    auto SingleManipulatorTarget<T, N, Tool, Target>::getError(const Vector &q) const -> Residual
    {
        Residual r;
        evaluate<false>(q, r, nullptr);
        return r;
    }

    template <class T, int N, class Tool, class Target>
    void SingleManipulatorTarget<T, N, Tool, Target>::getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const
    {
        evaluate<true>(q, error, &jacobian);
    }

    template <class First, class Second>
    WeightedCostSum<First, Second>::WeightedCostSum(First first, const Scalar &w1, Second second, const Scalar &w2)
      : first_(std::move(first)), second_(std::move(second)), w1_(w1), w2_(w2)
    {}

    template <class First, class Second>
    auto WeightedCostSum<First, Second>::getError(const Vector &q) const -> Residual
    {
        using std::sqrt;
        Residual r;
        r << sqrt(w1_) * first_.getError(q), sqrt(w2_) * second_.getError(q);
        return r;
    }

    template <class First, class Second>
    void WeightedCostSum<First, Second>::getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const
    {
        using std::sqrt;
        typename First::Residual r1;
        typename First::Jacobian j1;
        typename Second::Residual r2;
        typename Second::Jacobian j2;
        first_.getErrorAndJacobian(q, r1, j1);
        second_.getErrorAndJacobian(q, r2, j2);
        error << sqrt(w1_) * r1, sqrt(w2_) * r2;
        jacobian.resize(r1.size() + r2.size(), q.size());
        jacobian << sqrt(w1_) * j1, sqrt(w2_) * j2;
    }

    template <class T, int N>
    JointPostureCost<T, N>::JointPostureCost(const Manipulator<T, N> &manipulator, const Vector &reference)
      : manipulator_(&manipulator), reference_(reference)
    {}

    template <class T, int N>
    const Manipulator<T, N> &JointPostureCost<T, N>::getManipulator() const
    {
        return *manipulator_;
    }

    template <class T, int N>
    auto JointPostureCost<T, N>::getError(const Vector &q) const -> Residual
    {
        return q - reference_;
    }

    template <class T, int N>
    void JointPostureCost<T, N>::getErrorAndJacobian(const Vector &q, Residual &error, Jacobian &jacobian) const
    {
        error = q - reference_;
        jacobian.setIdentity(q.size(), q.size());
    }

}  // namespace gafro
