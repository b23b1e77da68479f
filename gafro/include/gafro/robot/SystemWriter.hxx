#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gafro/robot/SystemLoader.hpp>
#include <gafro/robot/SystemWriter.hpp>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace gafro
{
    namespace detail
    {
        /// A number as people write it: with 15 significant digits when that reads back within 4 units in
        /// the last place or within `absolute` (so that the rounding of a computation, 0.30000000000000004,
        /// is written 0.3), otherwise the shortest decimal that reads back exactly. -0 is written as 0.
        inline std::string readableNumber(double value, double absolute = 0)
        {
            if (value == 0)
            {
                return "0";
            }
            char buffer[64];
            std::snprintf(buffer, sizeof(buffer), "%.15g", value);
            const double back = std::strtod(buffer, nullptr);
            if (std::abs(back - value) <= std::max(absolute, 4 * std::abs(std::nextafter(value, 2 * value) - value)))
            {
                return buffer;
            }
            const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
            return std::string(buffer, result.ptr);
        }

        /// Coordinates of origins (metres or radians) come out of motor arithmetic with a rounding error of
        /// about 1e-16 of the largest: what lies within 1e-15 of zero is a zero, and 15 digits are exact
        /// within 1e-15.
        constexpr double origin_rounding = 1e-15;

        inline double snapped(double value)
        {
            return std::abs(value) < origin_rounding ? 0.0 : value;
        }

        /// Angles within 1e-14 of a multiple of pi/2 are that multiple (the rounding of a rotation matrix
        /// moves pi/2 by a few 1e-16).
        inline double snappedAngle(double angle)
        {
            const double k = std::round(angle / (M_PI / 2));
            return std::abs(angle - k * (M_PI / 2)) < 1e-14 ? k * (M_PI / 2) : angle;
        }

        inline std::string originList(double a, double b, double c)
        {
            return "[" + readableNumber(snapped(a), origin_rounding) + ", " + readableNumber(snapped(b), origin_rounding) + ", " +
                   readableNumber(snapped(c), origin_rounding) + "]";
        }

        template <class T>
        std::string numberList(std::initializer_list<T> values)
        {
            std::string s = "[";
            for (const T &v : values)
            {
                s += (s.size() > 1 ? ", " : "") + readableNumber(double(valueOf(v)));
            }
            return s + "]";
        }

        /// Roll, pitch, yaw with R = Rz(yaw) Ry(pitch) Rx(roll), as URDF writes rotations.
        template <class T>
        Eigen::Vector3d rollPitchYaw(const Eigen::Matrix<T, 3, 3> &rotation)
        {
            Eigen::Matrix3d r;
            for (int i = 0; i < 3; ++i)
            {
                for (int j = 0; j < 3; ++j)
                {
                    r(i, j) = double(valueOf(rotation(i, j)));
                }
            }
            const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
            if (std::hypot(r(0, 0), r(1, 0)) < 1e-12)
            {
                // Pitch +-pi/2: only roll -+ yaw is defined; put it all in roll.
                return Eigen::Vector3d(std::atan2(-r(1, 2), r(1, 1)), pitch, 0);
            }
            return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
        }

        template <class T>
        std::string originEntry(const Motor<T> &motor)
        {
            const Eigen::Matrix<T, 3, 1> t = motor.getTranslation();
            const Eigen::Vector3d rpy = rollPitchYaw<T>(motor.getRotor().toRotationMatrix());
            return "{xyz: " + originList(double(valueOf(t.x())), double(valueOf(t.y())), double(valueOf(t.z()))) + ", rpy: " +
                   originList(snappedAngle(rpy.x()), snappedAngle(rpy.y()), snappedAngle(rpy.z())) + "}";
        }

        /// A name as a YAML scalar: as it is when YAML reads it back as that text (an identifier that is not
        /// a YAML keyword), otherwise quoted with ' doubled.
        inline std::string quoted(const std::string &text)
        {
            static const char *const keywords[] = { "true", "false", "yes", "no", "on", "off", "null", "y", "n" };
            bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_');
            for (char c : text)
            {
                plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/');
            }
            std::string lower;
            for (char c : text)
            {
                lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            }
            for (const char *k : keywords)
            {
                plain = plain && lower != k;
            }
            if (plain)
            {
                return text;
            }
            std::string s = "'";
            for (char c : text)
            {
                s += c == '\'' ? std::string("''") : std::string(1, c);
            }
            return s + "'";
        }
    }  // namespace detail

    template <class T>
    std::string toRobotFile(const System<T> &system, const std::string &comment)
    {
        using detail::numberList;
        std::ostringstream out;
        if (!comment.empty())
        {
            out << "# " << comment << "\n";
        }
        out << "name: " << detail::quoted(system.getName()) << "\nlinks:\n";
        for (const Link<T> &link : system.getLinks())
        {
            out << "  - name: " << detail::quoted(link.getName()) << "\n";
            const Inertia<T> &inertia = link.getInertia();
            if (valueOf(inertia.mass()) != 0 || !inertia.tensorAboutCenterOfMass().isZero(0))
            {
                const auto &c = inertia.centerOfMass();
                // Entries within 1e-14 of the largest are the rounding of a rotated tensor's zeros.
                Eigen::Matrix<T, 3, 3> i = inertia.tensorAboutCenterOfMass();
                const double largest = double(valueOf(i.cwiseAbs().maxCoeff()));
                for (int k = 0; k < 9; ++k)
                {
                    if (std::abs(double(valueOf(i(k)))) <= 1e-14 * largest)
                    {
                        i(k) = T(0);
                    }
                }
                out << "    inertial:\n"
                    << "      origin: {xyz: " << numberList<T>({ c.x(), c.y(), c.z() }) << ", rpy: [0, 0, 0]}\n"
                    << "      mass: " << detail::readableNumber(double(valueOf(inertia.mass()))) << "\n"
                    << "      inertia: " << numberList<T>({ i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2), i(2, 2) }) << "\n";
            }
            const auto &visuals = link.getVisuals();
            if (!visuals.empty())
            {
                out << "    visual:\n";
            }
            for (const LinkVisual<T> &v : visuals)
            {
                out << "      - type: " << v.type << "\n        origin: " << detail::originEntry(v.origin) << "\n";
                if (!v.filename.empty())
                {
                    out << "        filename: " << detail::quoted(v.filename) << "\n";
                }
                for (const auto &[key, values] : v.parameters)
                {
                    out << "        " << key << ": ";
                    if (values.size() == 1)
                    {
                        out << detail::readableNumber(double(valueOf(values[0]))) << "\n";
                    }
                    else
                    {
                        std::string s = "[";
                        for (const T &x : values)
                        {
                            s += (s.size() > 1 ? ", " : "") + detail::readableNumber(double(valueOf(x)));
                        }
                        out << s << "]\n";
                    }
                }
            }
        }
        out << "joints:\n";
        for (const Joint<T> &joint : system.getJoints())
        {
            out << "  - name: " << detail::quoted(joint.getName()) << "\n"
                << "    type: " << toString(joint.getType()) << "\n"
                << "    parent: " << detail::quoted(joint.getParentLink()) << "\n"
                << "    child: " << detail::quoted(joint.getChildLink()) << "\n"
                << "    origin: " << detail::originEntry(joint.getFrame()) << "\n";
            if (joint.isMoving())
            {
                const auto &a = joint.getAxis();
                out << "    axis: " << numberList<T>({ a.x(), a.y(), a.z() }) << "\n";
                const JointLimits<T> &l = joint.getLimits();
                std::string limits;
                const std::pair<const char *, T> entries[] = { { "lower", l.lower }, { "upper", l.upper }, { "velocity", l.velocity }, { "effort", l.effort } };
                for (const auto &[key, value] : entries)
                {
                    if (std::isfinite(double(valueOf(value))))
                    {
                        limits += (limits.empty() ? "" : ", ") + std::string(key) + ": " + detail::readableNumber(double(valueOf(value)));
                    }
                }
                if (!limits.empty())
                {
                    out << "    limits: {" << limits << "}\n";
                }
                if (const auto &mimic = joint.getMimic())
                {
                    out << "    mimic: {joint: " << detail::quoted(mimic->joint) << ", multiplier: " << detail::readableNumber(double(valueOf(mimic->multiplier)))
                        << ", offset: " << detail::readableNumber(double(valueOf(mimic->offset))) << "}\n";
                }
            }
        }
        return out.str();
    }

    template <class T>
    void saveSystem(const System<T> &system, const std::string &path, const std::string &comment)
    {
        const std::string text = toRobotFile(system, comment);
        std::string temporary = path + ".XXXXXX";
        const int descriptor = ::mkstemp(temporary.data());
        if (descriptor < 0)
        {
            throw RobotFileError(path + ": cannot create a file beside it to write the robot file");
        }
        ::fchmod(descriptor, 0644);  // mkstemp creates 0600; a robot file is for everyone to read
        const bool written = ::write(descriptor, text.data(), text.size()) == static_cast<ssize_t>(text.size());
        const bool closed = ::close(descriptor) == 0;
        if (!written || !closed || std::rename(temporary.c_str(), path.c_str()) != 0)
        {
            std::remove(temporary.c_str());
            throw RobotFileError(path + ": cannot write the robot file");
        }
    }

}  // namespace gafro
