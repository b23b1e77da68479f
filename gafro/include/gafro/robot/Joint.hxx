#pragma once

#include <algorithm>
#include <cmath>
#include <gafro/robot/Joint.hpp>

namespace gafro
{
    inline const char *toString(JointType type)
    {
        switch (type)
        {
            case JointType::fixed:
                return "fixed";
            case JointType::revolute:
                return "revolute";
            case JointType::continuous:
                return "continuous";
            case JointType::prismatic:
                return "prismatic";
        }
        return "unknown";
    }

    template <class T>
    Joint<T>::Joint(std::string name, JointType type) : name_(std::move(name)), type_(type)
    {}

    template <class T>
    const std::string &Joint<T>::getName() const
    {
        return name_;
    }

    template <class T>
    JointType Joint<T>::getType() const
    {
        return type_;
    }

    template <class T>
    bool Joint<T>::isMoving() const
    {
        return type_ != JointType::fixed;
    }

    template <class T>
    void Joint<T>::setFrame(const Motor<T> &frame)
    {
        frame_ = frame;
    }

    template <class T>
    const Motor<T> &Joint<T>::getFrame() const
    {
        return frame_;
    }

    template <class T>
    void Joint<T>::setAxis(const Vector3 &axis)
    {
        using std::abs;
        // Divided by the largest coordinate first, so that the norm neither overflows (1e200) nor underflows
        // (1e-200); a NaN coordinate makes `largest` NaN, an infinite one infinite: both are kept as given.
        const auto largest = std::max({ abs(valueOf(axis.x())), abs(valueOf(axis.y())), abs(valueOf(axis.z())) });
        const bool finite = std::isfinite(valueOf(axis.x())) && std::isfinite(valueOf(axis.y())) && std::isfinite(valueOf(axis.z()));
        if (!finite || !(largest > 0))
        {
            axis_ = axis;
            return;
        }
        const Vector3 scaled = axis / T(largest);
        axis_ = scaled / scaled.norm();
    }

    template <class T>
    auto Joint<T>::getAxis() const -> const Vector3 &
    {
        return axis_;
    }

    template <class T>
    void Joint<T>::setLimits(const JointLimits<T> &limits)
    {
        limits_ = limits;
    }

    template <class T>
    const JointLimits<T> &Joint<T>::getLimits() const
    {
        return limits_;
    }

    template <class T>
    void Joint<T>::setMimic(const JointMimic<T> &mimic)
    {
        mimic_ = mimic;
    }

    template <class T>
    void Joint<T>::clearMimic()
    {
        mimic_.reset();
    }

    template <class T>
    const std::optional<JointMimic<T>> &Joint<T>::getMimic() const
    {
        return mimic_;
    }

    template <class T>
    bool Joint<T>::isFollower() const
    {
        return isMoving() && mimic_.has_value();
    }

    template <class T>
    void Joint<T>::setParentLink(std::string link)
    {
        parent_ = std::move(link);
    }

    template <class T>
    void Joint<T>::setChildLink(std::string link)
    {
        child_ = std::move(link);
    }

    template <class T>
    const std::string &Joint<T>::getParentLink() const
    {
        return parent_;
    }

    template <class T>
    const std::string &Joint<T>::getChildLink() const
    {
        return child_;
    }

    template <class T>
    Motor<T> Joint<T>::getMotor(const T &q) const
    {
        switch (type_)
        {
            case JointType::revolute:
            case JointType::continuous:
                return Motor<T>(frame_ * Rotor<T>::fromAxisAngle(axis_, q));
            case JointType::prismatic:
                return Motor<T>(frame_ * Translator<T>(Vector3(axis_ * q)));
            case JointType::fixed:
                break;
        }
        return frame_;
    }

}  // namespace gafro
