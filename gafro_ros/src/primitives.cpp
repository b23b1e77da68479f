#include <gafro/gafro.hpp>
#include <gafro_ros/primitives.hpp>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

namespace gafro_ros
{
    namespace
    {
        /// The entry message of an alternative of Primitive: its toMsg, or the multivector's own message.
        template <class Object>
        auto entryMsg(const Object &object)
        {
            if constexpr (std::is_same_v<Object, gafro_msgs::Multivector>)
            {
                return object;
            }
            else
            {
                return toMsg(object);
            }
        }

        template <class Object>
        using EntryOf = decltype(entryMsg(std::declval<const Object &>()));

        /// An entry message as the alternative of Primitive (searched from index I on) whose entry message it is,
        /// checked as fromMsg and coefficients() check it.
        template <std::size_t I = 0, class Entry>
        Primitive primitiveFromEntry(const Entry &entry)
        {
            using Object = std::variant_alternative_t<I, Primitive>;
            if constexpr (!std::is_same_v<EntryOf<Object>, Entry>)
            {
                return primitiveFromEntry<I + 1>(entry);
            }
            else if constexpr (std::is_same_v<Object, gafro_msgs::Multivector>)
            {
                (void)coefficients(entry);
                return Primitive(std::in_place_index<I>, entry);
            }
            else
            {
                Object object;
                fromMsg(entry, object);
                return Primitive(std::in_place_index<I>, std::move(object));
            }
        }
    }  // namespace

    const char *kindName(const Primitive &primitive)
    {
        static const char *const names[] = { "point", "point pair", "line", "circle", "plane", "sphere", "multivector" };
        static_assert(std::size(names) == std::variant_size_v<Primitive>, "a name for each alternative of Primitive");
        return names[primitive.index()];
    }

    std::size_t entryCount(const gafro_msgs::Primitives &message)
    {
        std::size_t count = 0;
        forEachList(message, [&count](const auto &list, const char *) { count += list.size(); });
        return count;
    }

    void fromMsg(const gafro_msgs::Primitives &message, std::vector<Primitive> &primitives)
    {
        const std::size_t count = entryCount(message);
        std::vector<Primitive> out;
        out.reserve(count);
        forEachEntry(message, [&out, count](const auto &entry, const char *list, std::size_t k) {
            try
            {
                out.push_back(primitiveFromEntry(entry));
            }
            catch (const std::invalid_argument &e)
            {
                // A message of one entry needs no name for it (the services' tool and target, a listed primitive).
                if (count == 1)
                {
                    throw;
                }
                throw std::invalid_argument(std::string(list) + "[" + std::to_string(k) + "]: " + e.what());
            }
        });
        primitives = std::move(out);
    }

    gafro_msgs::Primitives toMsg(const std::vector<Primitive> &primitives)
    {
        gafro_msgs::Primitives message;
        for (const Primitive &primitive : primitives)
        {
            std::visit([&message](const auto &object) { appendEntry(message, entryMsg(object)); }, primitive);
        }
        return message;
    }

}  // namespace gafro_ros
