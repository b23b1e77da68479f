#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/tf2.hpp>

namespace gafro_ros
{
    namespace
    {
        /// Runs `convert` (a toMsg): a primitive that converts in but not out (two points too close to resolve) is bad
        /// input, a std::invalid_argument like the others.
        template <class Convert>
        auto convertedOut(Convert convert)
        {
            try
            {
                return convert();
            }
            catch (const std::domain_error &e)
            {
                throw std::invalid_argument(e.what());
            }
        }

        template <class Object, class Message>
        Message moved(const Message &message, const gafro::Motor<double> &motor)
        {
            Object object;
            fromMsg(message, object);
            return convertedOut([&] { return toMsg(motor.apply(object)); });
        }

        /// The coefficients of the blades of grade g, moved by the motor and written back.
        template <int g>
        void moveGrade(Eigen::Matrix<double, 32, 1> &all, const gafro::Motor<double> &motor)
        {
            using Grade = gafro::MultivectorFromMask<double, gafro::gradeMask(g)>;
            constexpr auto blades = Grade::bladeList();
            typename Grade::Parameters x;
            for (int k = 0; k < Grade::size; ++k)
            {
                x(k) = all(blades[static_cast<std::size_t>(k)]);
            }
            const Grade y = motor.apply(Grade(x));
            for (int k = 0; k < Grade::size; ++k)
            {
                all(blades[static_cast<std::size_t>(k)]) = y.vector()(k);
            }
        }

    }  // namespace

    gafro_msgs::Multivector transformed(const gafro_msgs::Multivector &multivector, const gafro::Motor<double> &motor)
    {
        Eigen::Matrix<double, 32, 1> all = coefficients(multivector);
        std::uint32_t grades = 0;
        for (const std::uint8_t b : multivector.blades)
        {
            grades |= 1u << gafro::grade(b);
        }
        // A motor keeps grades: each grade is moved on its own, exactly. Grades 0 and 5 are invariant.
        moveGrade<1>(all, motor);
        moveGrade<2>(all, motor);
        moveGrade<3>(all, motor);
        moveGrade<4>(all, motor);
        gafro_msgs::Multivector out;
        for (int b = 0; b < 32; ++b)
        {
            if ((grades >> gafro::grade(b)) & 1u)
            {
                out.blades.push_back(static_cast<std::uint8_t>(b));
                out.values.push_back(all(b));
            }
        }
        return out;
    }

    Primitive transformed(const Primitive &primitive, const gafro::Motor<double> &motor)
    {
        return std::visit(
          [&motor](const auto &object) {
              using Object = std::decay_t<decltype(object)>;
              if constexpr (std::is_same_v<Object, gafro_msgs::Multivector>)
              {
                  return Primitive(std::in_place_type<Object>, transformed(object, motor));
              }
              else
              {
                  return Primitive(std::in_place_type<Object>, motor.apply(object));
              }
          },
          primitive);
    }

    gafro_msgs::Primitives transformed(const gafro_msgs::Primitives &primitives, const gafro::Motor<double> &motor)
    {
        std::vector<Primitive> list;
        fromMsg(primitives, list);
        for (Primitive &primitive : list)
        {
            primitive = transformed(primitive, motor);
        }
        return convertedOut([&list] { return toMsg(list); });
    }
}  // namespace gafro_ros

namespace tf2
{
    // `moved` computes the new field from `in` and `motor` before `out` is written: in and out may be the
    // same message.
#define GAFRO_ROS_DEFINE_TF2(Message, field, moved)                                                                                                \
    template <>                                                                                                                                     \
    const ros::Time &getTimestamp(const Message &message)                                                                                          \
    {                                                                                                                                               \
        return message.header.stamp;                                                                                                                \
    }                                                                                                                                               \
    template <>                                                                                                                                     \
    const std::string &getFrameId(const Message &message)                                                                                          \
    {                                                                                                                                               \
        return message.header.frame_id;                                                                                                             \
    }                                                                                                                                               \
    template <>                                                                                                                                     \
    void doTransform(const Message &in, Message &out, const geometry_msgs::TransformStamped &transform)                                            \
    {                                                                                                                                               \
        gafro::Motor<double> motor;                                                                                                                 \
        gafro_ros::fromMsg(transform.transform, motor);                                                                                             \
        auto result = moved;                                                                                                                        \
        out.header.seq = in.header.seq;                                                                                                             \
        out.header.stamp = transform.header.stamp;                                                                                                  \
        out.header.frame_id = transform.header.frame_id;                                                                                            \
        out.field = std::move(result);                                                                                                              \
    }

    GAFRO_ROS_DEFINE_TF2(gafro_msgs::PointStamped, point, gafro_ros::moved<gafro::Point<double>>(in.point, motor))
    GAFRO_ROS_DEFINE_TF2(gafro_msgs::PointPairStamped, point_pair, gafro_ros::moved<gafro::PointPair<double>>(in.point_pair, motor))
    GAFRO_ROS_DEFINE_TF2(gafro_msgs::LineStamped, line, gafro_ros::moved<gafro::Line<double>>(in.line, motor))
    GAFRO_ROS_DEFINE_TF2(gafro_msgs::CircleStamped, circle, gafro_ros::moved<gafro::Circle<double>>(in.circle, motor))
    GAFRO_ROS_DEFINE_TF2(gafro_msgs::PlaneStamped, plane, gafro_ros::moved<gafro::Plane<double>>(in.plane, motor))
    GAFRO_ROS_DEFINE_TF2(gafro_msgs::SphereStamped, sphere, gafro_ros::moved<gafro::Sphere<double>>(in.sphere, motor))
    GAFRO_ROS_DEFINE_TF2(gafro_msgs::MultivectorStamped, multivector, gafro_ros::transformed(in.multivector, motor))
    GAFRO_ROS_DEFINE_TF2(gafro_msgs::PrimitivesStamped, primitives, gafro_ros::transformed(in.primitives, motor))

#undef GAFRO_ROS_DEFINE_TF2
}  // namespace tf2
