// What the nodes that bring a tool onto a target share of a request: its one primitive per field, the tool, whether
// the pair can be reached, and the status a refused request answers.
#pragma once

#include <cstddef>
#include <exception>
#include <gafro_msgs/Primitives.h>
#include <gafro_ros/primitives.hpp>
#include <stdexcept>
#include <string>

namespace gafro_ros
{
    /// The largest number of joints a JointState of a request may name, and of entries a Primitives may hold.
    inline constexpr std::size_t max_request_entries = 1024;

    /// The one typed primitive of a request field: exactly one entry, not a multivector. Throws std::invalid_argument
    /// saying which of the two it is not, or why the entry is not valid.
    Primitive onlyPrimitive(const gafro_msgs::Primitives &primitives);

    /// A tool: one point, line or plane (onlyPrimitive's checks, then the kind). Throws std::invalid_argument.
    Primitive toolFromMsg(const gafro_msgs::Primitives &primitives);

    /// Throws std::invalid_argument when the tool cannot be asked onto the target: a pair gafro::SingleManipulatorTarget
    /// has no residual for (the message says which pairs it has), or an imaginary target (a negative squared radius:
    /// a negative radius in the messages) that has no real point to reach.
    void checkReachable(const Primitive &tool, const Primitive &target);

    /// A Primitives message holding one primitive.
    gafro_msgs::Primitives primitivesMsg(const Primitive &primitive);

    /// Runs `convert` and returns what it returns, prefixing the message of a std::invalid_argument it throws with the
    /// request field it is about ("tool: expected exactly one primitive, got 2").
    template <class Convert>
    auto requestField(const char *name, Convert convert);

    /// The status of a request refused by an exception: "transform_error: " for tf2's, "invalid_input: " for
    /// std::invalid_argument and std::domain_error (what the algebra refuses of a request, an imaginary round or a
    /// degenerate primitive, is the request's fault), "error: " for anything else, followed by its message. Empty for
    /// no exception.
    std::string refusalStatus(const std::exception_ptr &error);

    /// Runs `request`: empty when it ran through, else the refusalStatus of what it threw.
    template <class Request>
    std::string refusalOf(Request request);

    // ------------------------------------------------------------------------------------------------

    template <class Convert>
    auto requestField(const char *name, Convert convert)
    {
        try
        {
            return convert();
        }
        catch (const std::invalid_argument &e)
        {
            throw std::invalid_argument(std::string(name) + ": " + e.what());
        }
    }

    template <class Request>
    std::string refusalOf(Request request)
    {
        try
        {
            request();
        }
        catch (...)
        {
            return refusalStatus(std::current_exception());
        }
        return std::string();
    }

}  // namespace gafro_ros
