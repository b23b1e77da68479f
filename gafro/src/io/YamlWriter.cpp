// The YAML robot-file writer of gafro::io (schema: gafro/robots/README.md), on yaml-cpp's emitter.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <gafro/gafro.hpp>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hpp>
#include <gafro/robot/SystemWriter.hpp>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

namespace gafro
{
    namespace
    {
        /// A number as people write it: with 15 significant digits when that reads back within 4 units in
        /// the last place or within `absolute` (so that the rounding of a computation, 0.30000000000000004,
        /// is written 0.3), otherwise the shortest decimal that reads back exactly. -0 is written as 0.
        std::string readableNumber(double value, double absolute = 0)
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

        double snapped(double value)
        {
            return std::abs(value) < origin_rounding ? 0.0 : value;
        }

        /// Angles within 1e-14 of a multiple of pi/2 are that multiple (the rounding of a rotation matrix
        /// moves pi/2 by a few 1e-16).
        double snappedAngle(double angle)
        {
            const double k = std::round(angle / (M_PI / 2));
            return std::abs(angle - k * (M_PI / 2)) < 1e-14 ? k * (M_PI / 2) : angle;
        }

        /// Roll, pitch, yaw with R = Rz(yaw) Ry(pitch) Rx(roll), as URDF writes rotations.
        Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d &r)
        {
            const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
            if (std::hypot(r(0, 0), r(1, 0)) < 1e-12)
            {
                // Pitch +-pi/2: only roll -+ yaw is defined; put it all in roll.
                return Eigen::Vector3d(std::atan2(-r(1, 2), r(1, 1)), pitch, 0);
            }
            return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
        }

        /// A name as a YAML scalar: as it is when YAML reads it back as that text (an identifier that is not
        /// a YAML keyword), otherwise quoted with ' doubled.
        std::string quoted(const std::string &text)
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

        /// A name: plain where YAML reads it back as that text, else single-quoted.
        void emitName(YAML::Emitter &out, const std::string &name)
        {
            const std::string text = quoted(name);
            if (text == name)
            {
                out << name;
            }
            else
            {
                out << YAML::SingleQuoted << name;
            }
        }

        /// A flow list of numbers, each as readableNumber writes it.
        void emitNumbers(YAML::Emitter &out, std::initializer_list<double> values, double absolute = 0)
        {
            out << YAML::Flow << YAML::BeginSeq;
            for (const double v : values)
            {
                out << readableNumber(v, absolute);
            }
            out << YAML::EndSeq;
        }

        /// An origin as xyz and URDF roll-pitch-yaw, snapped to the rounding of motor arithmetic.
        void emitOrigin(YAML::Emitter &out, const Motor<double> &motor)
        {
            const Eigen::Vector3d t = motor.getTranslation();
            const Eigen::Vector3d rpy = rollPitchYaw(motor.getRotor().toRotationMatrix());
            out << YAML::Flow << YAML::BeginMap << YAML::Key << "xyz" << YAML::Value;
            emitNumbers(out, { snapped(t.x()), snapped(t.y()), snapped(t.z()) }, origin_rounding);
            out << YAML::Key << "rpy" << YAML::Value;
            emitNumbers(out, { snapped(snappedAngle(rpy.x())), snapped(snappedAngle(rpy.y())), snapped(snappedAngle(rpy.z())) }, origin_rounding);
            out << YAML::EndMap;
        }

        /// A link's inertial block (mass, centre of mass, tensor about it), when it has one.
        void emitInertial(YAML::Emitter &out, const Inertia<double> &inertia)
        {
            if (inertia.mass() == 0 && inertia.tensorAboutCenterOfMass().isZero(0))
            {
                return;
            }
            const Eigen::Vector3d &c = inertia.centerOfMass();
            // Entries within 1e-14 of the largest are the rounding of a rotated tensor's zeros.
            Eigen::Matrix3d i = inertia.tensorAboutCenterOfMass();
            const double largest = i.cwiseAbs().maxCoeff();
            i = i.unaryExpr([largest](double x) { return std::abs(x) <= 1e-14 * largest ? 0.0 : x; });
            out << YAML::Key << "inertial" << YAML::Value << YAML::BeginMap;
            out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "xyz" << YAML::Value;
            emitNumbers(out, { c.x(), c.y(), c.z() });
            out << YAML::Key << "rpy" << YAML::Value;
            emitNumbers(out, { 0, 0, 0 });
            out << YAML::EndMap;
            out << YAML::Key << "mass" << YAML::Value << readableNumber(inertia.mass());
            out << YAML::Key << "inertia" << YAML::Value;
            emitNumbers(out, { i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2), i(2, 2) });
            out << YAML::EndMap;
        }

        /// One visual shape: type, origin, file name, the shape's parameters (a number or a list).
        void emitVisual(YAML::Emitter &out, const LinkVisual<double> &visual)
        {
            out << YAML::BeginMap << YAML::Key << "type" << YAML::Value << visual.type;
            out << YAML::Key << "origin" << YAML::Value;
            emitOrigin(out, visual.origin);
            if (!visual.filename.empty())
            {
                out << YAML::Key << "filename" << YAML::Value;
                emitName(out, visual.filename);
            }
            for (const auto &[key, values] : visual.parameters)
            {
                out << YAML::Key << key << YAML::Value;
                if (values.size() == 1)
                {
                    out << readableNumber(values[0]);
                    continue;
                }
                out << YAML::Flow << YAML::BeginSeq;
                for (const double x : values)
                {
                    out << readableNumber(x);
                }
                out << YAML::EndSeq;
            }
            out << YAML::EndMap;
        }

        void emitLink(YAML::Emitter &out, const Link<double> &link)
        {
            out << YAML::BeginMap << YAML::Key << "name" << YAML::Value;
            emitName(out, link.getName());
            emitInertial(out, link.getInertia());
            if (!link.getVisuals().empty())
            {
                out << YAML::Key << "visual" << YAML::Value << YAML::BeginSeq;
                for (const LinkVisual<double> &v : link.getVisuals())
                {
                    emitVisual(out, v);
                }
                out << YAML::EndSeq;
            }
            out << YAML::EndMap;
        }

        /// A moving joint's axis, its finite limits and its mimic.
        void emitMotion(YAML::Emitter &out, const Joint<double> &joint)
        {
            const Eigen::Vector3d &a = joint.getAxis();
            out << YAML::Key << "axis" << YAML::Value;
            emitNumbers(out, { a.x(), a.y(), a.z() });
            const JointLimits<double> &l = joint.getLimits();
            const std::pair<const char *, double> entries[] = {
                { "lower", l.lower }, { "upper", l.upper }, { "velocity", l.velocity }, { "effort", l.effort }
            };
            if (std::any_of(std::begin(entries), std::end(entries), [](const auto &e) { return std::isfinite(e.second); }))
            {
                out << YAML::Key << "limits" << YAML::Value << YAML::Flow << YAML::BeginMap;
                for (const auto &[key, value] : entries)
                {
                    if (std::isfinite(value))
                    {
                        out << YAML::Key << key << YAML::Value << readableNumber(value);
                    }
                }
                out << YAML::EndMap;
            }
            if (const auto &mimic = joint.getMimic())
            {
                out << YAML::Key << "mimic" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "joint" << YAML::Value;
                emitName(out, mimic->joint);
                out << YAML::Key << "multiplier" << YAML::Value << readableNumber(mimic->multiplier);
                out << YAML::Key << "offset" << YAML::Value << readableNumber(mimic->offset) << YAML::EndMap;
            }
        }

        void emitJoint(YAML::Emitter &out, const Joint<double> &joint)
        {
            out << YAML::BeginMap << YAML::Key << "name" << YAML::Value;
            emitName(out, joint.getName());
            out << YAML::Key << "type" << YAML::Value << toString(joint.getType());
            out << YAML::Key << "parent" << YAML::Value;
            emitName(out, joint.getParentLink());
            out << YAML::Key << "child" << YAML::Value;
            emitName(out, joint.getChildLink());
            out << YAML::Key << "origin" << YAML::Value;
            emitOrigin(out, joint.getFrame());
            if (joint.isMoving())
            {
                emitMotion(out, joint);
            }
            out << YAML::EndMap;
        }

        /// The named configurations, each {joint: position} in the order of the system's joints.
        void emitConfigurations(YAML::Emitter &out, const System<double> &system)
        {
            if (system.getNamedConfigurations().empty())
            {
                return;
            }
            out << YAML::Key << "configurations" << YAML::Value << YAML::BeginMap;
            for (const auto &[name, positions] : system.getNamedConfigurations())
            {
                out << YAML::Key;
                emitName(out, name);
                out << YAML::Value << YAML::Flow << YAML::BeginMap;
                for (const std::string &joint : system.getJointNames())
                {
                    if (const auto p = positions.find(joint); p != positions.end())
                    {
                        out << YAML::Key;
                        emitName(out, joint);
                        out << YAML::Value << readableNumber(p->second);
                    }
                }
                out << YAML::EndMap;
            }
            out << YAML::EndMap;
        }
    }  // namespace

    template <>
    std::string toRobotFile<double>(const System<double> &system, const std::string &comment)
    {
        YAML::Emitter out;
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value;
        emitName(out, system.getName());
        out << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
        for (const Link<double> &link : system.getLinks())
        {
            emitLink(out, link);
        }
        out << YAML::EndSeq << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
        for (const Joint<double> &joint : system.getJoints())
        {
            emitJoint(out, joint);
        }
        out << YAML::EndSeq;
        emitConfigurations(out, system);
        out << YAML::EndMap;
        if (!out.good())
        {
            throw RobotFileError("the robot file of '" + system.getName() + "' cannot be written: " + out.GetLastError());
        }
        return (comment.empty() ? std::string() : "# " + comment + "\n") + out.c_str() + "\n";
    }

    template <>
    void saveSystem<double>(const System<double> &system, const std::string &path, const std::string &comment)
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
