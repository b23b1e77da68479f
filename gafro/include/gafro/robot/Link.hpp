// Links: rigid bodies of a system.
#pragma once

#include <gafro/physics/Inertia.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gafro
{
    /// Visual geometry of a link, for display: a primitive (box: size; cylinder: radius, length; sphere:
    /// radius) or a mesh (filename, scale), placed by `origin` in the link frame.
    template <class T>
    struct LinkVisual
    {
        std::string type;
        Motor<T> origin;
        std::map<std::string, std::vector<T>> parameters;
        std::string filename;
    };

    template <class T>
    class Link
    {
      public:
        explicit Link(std::string name);

        const std::string &getName() const;

        void setInertia(const Inertia<T> &inertia);
        const Inertia<T> &getInertia() const;

        void setVisual(const LinkVisual<T> &visual);
        const std::optional<LinkVisual<T>> &getVisual() const;

      private:
        std::string name_;
        Inertia<T> inertia_;
        std::optional<LinkVisual<T>> visual_;
    };

}  // namespace gafro
