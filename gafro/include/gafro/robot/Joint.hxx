#pragma once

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
        axis_ = axis;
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
