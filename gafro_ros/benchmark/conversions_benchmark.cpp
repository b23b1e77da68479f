// ns per toMsg and fromMsg for each primitive, and the time to load the Panda from its URDF.
#include <benchmark/benchmark.h>
#include <fstream>
#include <gafro/urdf.hpp>
#include <gafro_ros/conversions.hpp>
#include <sstream>

namespace
{
    using namespace gafro;

    const Point<double> a(0.3, -0.2, 0.5), b(1.1, 0.4, 0.2), c(-0.4, 0.9, 0.7), d(0.2, 0.1, -0.6);

    template <class Primitive>
    void toMessage(benchmark::State &state, const Primitive &primitive)
    {
        for (auto _ : state)
        {
            auto message = gafro_ros::toMsg(primitive);
            benchmark::DoNotOptimize(message);
        }
    }

    template <class Primitive>
    void fromMessage(benchmark::State &state, const Primitive &primitive)
    {
        const auto message = gafro_ros::toMsg(primitive);
        Primitive out;
        for (auto _ : state)
        {
            gafro_ros::fromMsg(message, out);
            benchmark::DoNotOptimize(out);
        }
    }

    const Motor<double> motor(Translator<double>(Eigen::Vector3d(0.1, 0.2, 0.3)), Rotor<double>::fromAxisAngle(Eigen::Vector3d(1, 2, 3), 0.7));

#define GAFRO_ROS_BENCHMARK_PRIMITIVE(Name, value)                                                                                                \
    BENCHMARK_CAPTURE(toMessage, Name, value);                                                                                                     \
    BENCHMARK_CAPTURE(fromMessage, Name, value);

    GAFRO_ROS_BENCHMARK_PRIMITIVE(Point, a)
    GAFRO_ROS_BENCHMARK_PRIMITIVE(PointPair, PointPair<double>(a, b))
    GAFRO_ROS_BENCHMARK_PRIMITIVE(Line, Line<double>(a, b))
    GAFRO_ROS_BENCHMARK_PRIMITIVE(Circle, Circle<double>(a, b, c))
    GAFRO_ROS_BENCHMARK_PRIMITIVE(Plane, Plane<double>(a, b, c))
    GAFRO_ROS_BENCHMARK_PRIMITIVE(Sphere, Sphere<double>(a, b, c, d))
    GAFRO_ROS_BENCHMARK_PRIMITIVE(Motor_as_Pose, motor)
    GAFRO_ROS_BENCHMARK_PRIMITIVE(Motor_as_Multivector, static_cast<const Motor<double>::Base &>(motor))

    std::string pandaUrdf()
    {
        std::ifstream file(GAFRO_ROBOT_URDF);
        std::stringstream s;
        s << file.rdbuf();
        return s.str();
    }

    void loadPandaUrdf(benchmark::State &state)
    {
        const std::string xml = pandaUrdf();
        for (auto _ : state)
        {
            System<double> system = loadSystemFromUrdfString<double>(xml, "panda.urdf");
            benchmark::DoNotOptimize(system);
        }
    }
    BENCHMARK(loadPandaUrdf)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
