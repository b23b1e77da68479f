// gafro_msgs/Primitives as a list of gafro objects, and the one place that names the message's seven lists: whatever
// reads, writes or walks a Primitives message goes through forEachList.
#pragma once

#include <cstddef>
#include <gafro_msgs/CircleStamped.h>
#include <gafro_msgs/LineStamped.h>
#include <gafro_msgs/MultivectorStamped.h>
#include <gafro_msgs/PlaneStamped.h>
#include <gafro_msgs/PointPairStamped.h>
#include <gafro_msgs/PointStamped.h>
#include <gafro_msgs/Primitives.h>
#include <gafro_msgs/SphereStamped.h>
#include <gafro_ros/conversions.hpp>
#include <type_traits>
#include <variant>
#include <vector>

namespace gafro_ros
{
    /// One entry of a gafro_msgs/Primitives message. The alternatives are in the order of the message's lists: the six
    /// typed primitives, then a general multivector, which stays the checked message it came as (its blades in the
    /// order given, listed zeros kept): no gafro type holds any set of blades.
    using Primitive = std::variant<gafro::Point<double>, gafro::PointPair<double>, gafro::Line<double>, gafro::Circle<double>, gafro::Plane<double>,
                                   gafro::Sphere<double>, gafro_msgs::Multivector>;

    /// The kind of a primitive as the messages and the README name it: "point", "point pair", "line", "circle", "plane",
    /// "sphere" or "multivector".
    const char *kindName(const Primitive &primitive);

    /// The entries of a message in its order (the points first, the multivectors last), each checked as fromMsg checks
    /// its message and a multivector as coefficients() checks it. Throws std::invalid_argument for the first entry that
    /// is not valid; when the message holds more than one entry, its message starts with the entry ("spheres[3]: ...").
    void fromMsg(const gafro_msgs::Primitives &message, std::vector<Primitive> &primitives);

    /// Each primitive appended to its list, in order (a multivector as it is). Throws std::domain_error where the
    /// primitive's toMsg does (an imaginary point pair, a flat circle).
    gafro_msgs::Primitives toMsg(const std::vector<Primitive> &primitives);

    /// The number of entries of all seven lists together.
    std::size_t entryCount(const gafro_msgs::Primitives &message);

    /// visit(list, name) for each of the seven lists of a message (const or not), in the message's order, with the
    /// field's name: "points", "point_pairs", "lines", "circles", "planes", "spheres", "multivectors".
    template <class Primitives, class Visit>
    void forEachList(Primitives &message, Visit &&visit);

    /// visit(entry, name, k) for every entry of a message, in its order: the k-th message (a gafro_msgs::Point, ...,
    /// gafro_msgs::Multivector) of the list `name`, for error messages such as "spheres[3]: ...".
    template <class Visit>
    void forEachEntry(const gafro_msgs::Primitives &message, Visit &&visit);

    /// Appends an entry message (a gafro_msgs::Point, ..., gafro_msgs::Multivector) to the list of its type.
    template <class Entry>
    void appendEntry(gafro_msgs::Primitives &message, const Entry &entry);

    /// The Stamped message of an entry message and the entry's member in it: Stamped<gafro_msgs::Point>::type is
    /// gafro_msgs::PointStamped, Stamped<gafro_msgs::Point>::entry is &gafro_msgs::PointStamped::point.
    template <class Entry>
    struct Stamped;

    // ------------------------------------------------------------------------------------------------

    template <class Primitives, class Visit>
    void forEachList(Primitives &message, Visit &&visit)
    {
        static_assert(std::is_same_v<std::remove_const_t<Primitives>, gafro_msgs::Primitives>, "forEachList walks a gafro_msgs::Primitives");
        visit(message.points, "points");
        visit(message.point_pairs, "point_pairs");
        visit(message.lines, "lines");
        visit(message.circles, "circles");
        visit(message.planes, "planes");
        visit(message.spheres, "spheres");
        visit(message.multivectors, "multivectors");
    }

    template <class Visit>
    void forEachEntry(const gafro_msgs::Primitives &message, Visit &&visit)
    {
        forEachList(message, [&visit](const auto &list, const char *name) {
            for (std::size_t k = 0; k < list.size(); ++k)
            {
                visit(list[k], name, k);
            }
        });
    }

#define GAFRO_ROS_STAMPED(Entry, member)                                                                                                             \
    template <>                                                                                                                                      \
    struct Stamped<gafro_msgs::Entry>                                                                                                                \
    {                                                                                                                                                \
        using type = gafro_msgs::Entry##Stamped;                                                                                                     \
        static constexpr auto entry = &type::member;                                                                                                 \
    };

    GAFRO_ROS_STAMPED(Point, point)
    GAFRO_ROS_STAMPED(PointPair, point_pair)
    GAFRO_ROS_STAMPED(Line, line)
    GAFRO_ROS_STAMPED(Circle, circle)
    GAFRO_ROS_STAMPED(Plane, plane)
    GAFRO_ROS_STAMPED(Sphere, sphere)
    GAFRO_ROS_STAMPED(Multivector, multivector)

#undef GAFRO_ROS_STAMPED

    template <class Entry>
    void appendEntry(gafro_msgs::Primitives &message, const Entry &entry)
    {
        // Stamped is defined for the seven entry messages only: anything else is refused here.
        static_assert(sizeof(Stamped<Entry>) > 0, "appendEntry takes an entry message of gafro_msgs/Primitives");
        forEachList(message, [&entry](auto &list, const char *) {
            if constexpr (std::is_same_v<typename std::decay_t<decltype(list)>::value_type, Entry>)
            {
                list.push_back(entry);
            }
        });
    }

}  // namespace gafro_ros
