#pragma once

#include <gafro/robot/Link.hpp>

namespace gafro
{
    template <class T>
    Link<T>::Link(std::string name) : name_(std::move(name))
    {}

    template <class T>
    const std::string &Link<T>::getName() const
    {
        return name_;
    }

    template <class T>
    void Link<T>::setInertia(const Inertia<T> &inertia)
    {
        inertia_ = inertia;
    }

    template <class T>
    const Inertia<T> &Link<T>::getInertia() const
    {
        return inertia_;
    }

    template <class T>
    void Link<T>::addVisual(const LinkVisual<T> &visual)
    {
        visuals_.push_back(visual);
    }

    template <class T>
    const std::vector<LinkVisual<T>> &Link<T>::getVisuals() const
    {
        return visuals_;
    }

}  // namespace gafro
