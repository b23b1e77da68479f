#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/tf2.hpp>

namespace gafro_ros
{
    namespace
    {
        template <class Primitive, class Message>
        Message moved(const Message &message, const gafro::Motor<double> &motor)
        {
            Primitive primitive;
            fromMsg(message, primitive);
            try
            {
                return toMsg(motor.apply(primitive));
            }
            catch (const std::domain_error &e)
            {
                // A primitive that converts in but not out (two points too close to resolve): bad input.
                throw std::invalid_argument(e.what());
            }
        }

        /// The coefficients of the blades of one grade, moved by the motor and written back.
        template <int... blades>
        void moveGrade(Eigen::Matrix<double, 32, 1> &all, const gafro::Motor<double> &motor)
        {
            using Grade = gafro::Multivector<double, blades...>;
            typename Grade::Parameters x;
            int k = 0;
            ((x(k++) = all(blades)), ...);
            const Grade y = motor.apply(Grade(x));
            k = 0;
            ((all(blades) = y.vector()(k++)), ...);
        }

    }  // namespace

    gafro_msgs::Multivector transformed(const gafro_msgs::Multivector &multivector, const gafro::Motor<double> &motor)
    {
        Eigen::Matrix<double, 32, 1> all = coefficients(multivector);
        std::uint32_t grades = 0;
        for (const std::uint8_t b : multivector.blades)
        {
            grades |= 1u << __builtin_popcount(b);
        }
        // A motor keeps grades: each grade is moved on its own, exactly. Grades 0 and 5 are invariant.
        moveGrade<1, 2, 4, 8, 16>(all, motor);
        moveGrade<3, 5, 6, 9, 10, 12, 17, 18, 20, 24>(all, motor);
        moveGrade<7, 11, 13, 14, 19, 21, 22, 25, 26, 28>(all, motor);
        moveGrade<15, 23, 27, 29, 30>(all, motor);
        gafro_msgs::Multivector out;
        for (int b = 0; b < 32; ++b)
        {
            if ((grades >> __builtin_popcount(b)) & 1u)
            {
                out.blades.push_back(static_cast<std::uint8_t>(b));
                out.values.push_back(all(b));
            }
        }
        return out;
    }

    gafro_msgs::Primitives transformed(const gafro_msgs::Primitives &primitives, const gafro::Motor<double> &motor)
    {
        gafro_msgs::Primitives out;
        for (const auto &x : primitives.points)
        {
            out.points.push_back(moved<gafro::Point<double>>(x, motor));
        }
        for (const auto &x : primitives.point_pairs)
        {
            out.point_pairs.push_back(moved<gafro::PointPair<double>>(x, motor));
        }
        for (const auto &x : primitives.lines)
        {
            out.lines.push_back(moved<gafro::Line<double>>(x, motor));
        }
        for (const auto &x : primitives.circles)
        {
            out.circles.push_back(moved<gafro::Circle<double>>(x, motor));
        }
        for (const auto &x : primitives.planes)
        {
            out.planes.push_back(moved<gafro::Plane<double>>(x, motor));
        }
        for (const auto &x : primitives.spheres)
        {
            out.spheres.push_back(moved<gafro::Sphere<double>>(x, motor));
        }
        for (const auto &x : primitives.multivectors)
        {
            out.multivectors.push_back(transformed(x, motor));
        }
        return out;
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
