// Links: rigid bodies of a system.
#pragma once

#include <gafro/physics/Inertia.hpp>
#include <map>
#include <string>
#include <vector>

namespace gafro
{
    /// Visual geometry of a link, for display: a primitive (box: size {x, y, z}; cylinder: radius {r},
    /// length {l}; sphere: radius {r}) or a mesh (filename, and scale {sx, sy, sz} when given), placed by
    /// `origin` in the link frame. Lengths are metres.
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

        [[nodiscard]] const std::string &getName() const;

        void setInertia(const Inertia<T> &inertia);
        [[nodiscard]] const Inertia<T> &getInertia() const;

        /// A link may have several visual shapes (URDF allows any number); they are kept in order.
        void addVisual(const LinkVisual<T> &visual);
        [[nodiscard]] const std::vector<LinkVisual<T>> &getVisuals() const;

      private:
        std::string name_;
        Inertia<T> inertia_;
        std::vector<LinkVisual<T>> visuals_;
    };

}  // namespace gafro
