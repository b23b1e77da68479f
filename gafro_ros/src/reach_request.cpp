#include <gafro/gafro.hpp>
#include <gafro/optimization/SingleManipulatorTarget.hpp>
#include <gafro_ros/reach_request.hpp>
#include <tf2/exceptions.h>
#include <type_traits>
#include <variant>
#include <vector>

namespace gafro_ros
{
    Primitive onlyPrimitive(const gafro_msgs::Primitives &p)
    {
        const std::size_t count = entryCount(p);
        if (count != 1)
        {
            throw std::invalid_argument("expected exactly one primitive, got " + std::to_string(count));
        }
        if (!p.multivectors.empty())
        {
            throw std::invalid_argument("expected a typed primitive (point, point pair, line, circle, plane or sphere), got a multivector");
        }
        std::vector<Primitive> one;
        fromMsg(p, one);
        return one.front();
    }

    Primitive toolFromMsg(const gafro_msgs::Primitives &p)
    {
        Primitive tool = onlyPrimitive(p);
        if (!std::holds_alternative<gafro::Point<double>>(tool) && !std::holds_alternative<gafro::Line<double>>(tool) &&
            !std::holds_alternative<gafro::Plane<double>>(tool))
        {
            throw std::invalid_argument("expected a point, a line or a plane");
        }
        return tool;
    }

    void checkReachable(const Primitive &tool, const Primitive &target)
    {
        const bool supported = std::visit(
          [](const auto &t, const auto &x) {
              return gafro::detail::TargetResidual<double, std::decay_t<decltype(t)>, std::decay_t<decltype(x)>>::size() > 0;
          },
          tool, target);
        if (!supported)
        {
            throw std::invalid_argument(std::string("a ") + kindName(tool) + " tool onto a " + kindName(target) +
                                        " target is not supported (supported: a point onto a point, line, point pair, circle, plane or "
                                        "sphere; a line onto a point, line or plane; a plane onto a plane)");
        }
        // An imaginary round (negative squared radius: a negative radius in the messages) has no real point to reach.
        std::visit(
          [&target](const auto &x) {
              using X = std::decay_t<decltype(x)>;
              if constexpr (std::is_same_v<X, gafro::Sphere<double>> || std::is_same_v<X, gafro::Circle<double>> ||
                            std::is_same_v<X, gafro::PointPair<double>>)
              {
                  const double squared = x.getSquaredRadius();
                  if (!(squared >= 0))
                  {
                      throw std::invalid_argument(std::string("target: an imaginary ") + kindName(target) + " (squared radius " +
                                                  std::to_string(squared) + ") has no point to reach; expected a radius >= 0");
                  }
              }
          },
          target);
    }

    gafro_msgs::Primitives primitivesMsg(const Primitive &primitive)
    {
        return toMsg(std::vector<Primitive>{ primitive });
    }

    std::string refusalStatus(const std::exception_ptr &error)
    {
        if (!error)
        {
            return std::string();
        }
        try
        {
            std::rethrow_exception(error);
        }
        catch (const tf2::TransformException &e)
        {
            return std::string("transform_error: ") + e.what();
        }
        catch (const std::invalid_argument &e)
        {
            return std::string("invalid_input: ") + e.what();
        }
        catch (const std::domain_error &e)
        {
            return std::string("invalid_input: ") + e.what();
        }
        catch (const std::exception &e)
        {
            return std::string("error: ") + e.what();
        }
        catch (...)
        {
            return "error: an exception that is not a std::exception";
        }
    }

}  // namespace gafro_ros
