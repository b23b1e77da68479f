#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gafro/robot/NearestNames.hxx>
#include <gafro/robot/RobotFileLimits.hpp>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hpp>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>
#include <yaml-cpp/yaml.h>

#ifndef GAFRO_ROBOT_DIRECTORY
#define GAFRO_ROBOT_DIRECTORY ""
#endif

namespace gafro
{
    inline std::string robotDirectory()
    {
        namespace fs = std::filesystem;
        // Where the shipped robots are, in order: the environment's choice; the directory the CMake target
        // names (the source tree when built, the install prefix when installed, wherever it was moved to);
        // beside this header, as <prefix>/include/gafro/robot/ relates to <prefix>/share/gafro/robots when
        // installed and to gafro/robots in the source tree (what a build with pkg-config or -I finds).
        std::vector<std::string> tried;
        auto holds_robots = [&tried](const fs::path &directory) {
            std::error_code error;
            tried.push_back(directory.string());
            return fs::is_regular_file(directory / "panda.yaml", error);
        };
        if (const char *environment = std::getenv("GAFRO_ROBOT_DIRECTORY"); environment && *environment)
        {
            if (holds_robots(environment))
            {
                return environment;
            }
            throw RobotFileError(std::string("GAFRO_ROBOT_DIRECTORY is '") + environment +
                                 "': expected a directory holding gafro's robot files (panda.yaml, ur5.yaml)");
        }
        if (const std::string configured = GAFRO_ROBOT_DIRECTORY; !configured.empty() && holds_robots(configured))
        {
            return configured;
        }
        const fs::path header = fs::path(__FILE__).parent_path();
        for (const fs::path &candidate : { header / ".." / ".." / ".." / "share" / "gafro" / "robots", header / ".." / ".." / ".." / "robots" })
        {
            if (holds_robots(candidate))
            {
                return candidate.lexically_normal().string();
            }
        }
        std::string list;
        for (const std::string &t : tried)
        {
            list += (list.empty() ? "" : ", ") + t;
        }
        throw RobotFileError("gafro's robot files (panda.yaml, ur5.yaml) were not found; tried: " + list +
                             ". Set the environment variable GAFRO_ROBOT_DIRECTORY to the directory that holds them "
                             "(<prefix>/share/gafro/robots of an installed gafro)");
    }

    namespace detail
    {
        /// A range of accepted values, for the checks of the YAML and URDF loaders and their messages.
        struct NumberRange
        {
            double lower;
            double upper;
            const char *unit;  // "" for none
        };

        /// The ranges of RobotFileLimits, with their units.
        inline NumberRange coordinateRange()
        {
            return { -RobotFileLimits::length(), RobotFileLimits::length(), "m" };
        }
        inline NumberRange sizeRange()
        {
            return { 0, RobotFileLimits::length(), "m" };
        }
        inline NumberRange angleRange()
        {
            return { -RobotFileLimits::angle(), RobotFileLimits::angle(), "rad" };
        }
        inline NumberRange positionRange(const char *unit)
        {
            return { -RobotFileLimits::position(), RobotFileLimits::position(), unit };
        }
        inline NumberRange massRange()
        {
            return { 0, RobotFileLimits::mass(), "kg" };
        }
        inline NumberRange inertiaRange()
        {
            return { -RobotFileLimits::inertia(), RobotFileLimits::inertia(), "kg m^2" };
        }
        inline NumberRange scaleRange()
        {
            return { -RobotFileLimits::scale(), RobotFileLimits::scale(), "" };
        }
        inline NumberRange mimicMultiplierRange()
        {
            return { -RobotFileLimits::mimicMultiplier(), RobotFileLimits::mimicMultiplier(), "" };
        }
        /// Velocity and effort limits: any finite value >= 0 (infinite: no limit, written by leaving it out).
        inline NumberRange rateRange()
        {
            return { 0, std::numeric_limits<double>::infinity(), "" };
        }

        inline bool inRange(double value, const NumberRange &range)
        {
            return value >= range.lower && value <= range.upper;
        }

        /// A number as people write a bound: 1e6 rather than 1e+06, 12.5664 for 4 pi.
        inline std::string boundText(double value)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof(buffer), "%g", value);
            std::string text = buffer;
            const std::size_t e = text.find('e');
            if (e == std::string::npos)
            {
                return text;
            }
            std::string exponent = text.substr(e + 1);
            const bool negative = exponent.front() == '-';
            exponent.erase(0, exponent.find_first_not_of("+-0"));
            return text.substr(0, e + 1) + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
        }

        /// "in [-1e6, 1e6] m", ">= 0".
        inline std::string rangeText(const NumberRange &range)
        {
            const std::string unit = *range.unit ? std::string(" ") + range.unit : std::string();
            if (std::isinf(range.upper))
            {
                return ">= " + boundText(range.lower) + unit;
            }
            return "in [" + boundText(range.lower) + ", " + boundText(range.upper) + "]" + unit;
        }

        /// "<label> must be <range>, got <value>"; `optional`: the key may be left out.
        inline std::string rangeProblem(const std::string &label, const NumberRange &range, const std::string &value, bool optional = false)
        {
            return label + " must be " + rangeText(range) + (optional ? " (or absent)" : "") + ", got " + value;
        }

        enum class NumberText
        {
            number,
            not_a_number,
            out_of_range  // a number beyond the range of double (1e400)
        };

        /// Reads all of `text` as a decimal number (sign, digits, point, exponent), in any locale; YAML's
        /// .inf, -.inf and .nan give infinities and NaN. Anything else, trailing characters included, is not a
        /// number.
        inline NumberText parseNumber(const std::string &text, double &value)
        {
            std::string_view s(text);
            const bool signed_text = !s.empty() && (s.front() == '+' || s.front() == '-');
            const bool negative = signed_text && s.front() == '-';
            if (signed_text)
            {
                s.remove_prefix(1);
            }
            if (s == ".inf" || s == ".Inf" || s == ".INF")
            {
                value = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
                return NumberText::number;
            }
            if (!signed_text && (s == ".nan" || s == ".NaN" || s == ".NAN"))
            {
                value = std::numeric_limits<double>::quiet_NaN();
                return NumberText::number;
            }
            // A digit or a point first: from_chars would also read "inf" and "nan", which YAML spells otherwise.
            if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())) || s.front() == '.'))
            {
                return NumberText::not_a_number;
            }
            double v = 0;
            const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
            if (end != s.data() + s.size())
            {
                return NumberText::not_a_number;
            }
            if (error == std::errc::result_out_of_range)
            {
                return NumberText::out_of_range;
            }
            if (error != std::errc())
            {
                return NumberText::not_a_number;
            }
            value = negative ? -v : v;
            return NumberText::number;
        }

        /// An entry of a map of a robot file: its key, the line of the key and its value.
        struct Field
        {
            std::string key;
            int line;
            YAML::Node value;
        };

        /// The entries of a map of a robot file, in the order of the file (repeated keys included, which
        /// yaml-cpp keeps but hides behind the first).
        struct Fields
        {
            int line = 0;  // of the key or list entry that holds the map
            std::vector<Field> entries;

            const Field *find(const std::string &key) const
            {
                for (const Field &f : entries)
                {
                    if (f.key == key)
                    {
                        return &f;
                    }
                }
                return nullptr;
            }
        };

        class RobotFileReader
        {
          public:
            explicit RobotFileReader(std::string source) : source_(std::move(source))
            {}

            [[noreturn]] void fail(int line, const std::string &message) const
            {
                throw RobotFileError(source_ + ":" + std::to_string(std::max(line, 1)) + ": " + message);
            }

            /// The line of `node`; `fallback` for a node without a position (an empty value, whose position
            /// yaml-cpp gives as that of the next token, so the line of its key is used instead).
            static int lineOf(const YAML::Node &node, int fallback)
            {
                if (!node.IsDefined() || node.IsNull() || node.Mark().line < 0)
                {
                    return fallback;
                }
                return node.Mark().line + 1;
            }

            static int lineOf(const Field &field)
            {
                return lineOf(field.value, field.line);
            }

            /// What a value is, for messages: "nothing", "a list of 2", "a map", "'text'".
            static std::string describe(const YAML::Node &node)
            {
                if (!node.IsDefined() || node.IsNull())
                {
                    return "nothing";
                }
                if (node.IsSequence())
                {
                    return "a list of " + std::to_string(node.size());
                }
                if (node.IsMap())
                {
                    return "a map";
                }
                return "'" + node.Scalar() + "'";
            }

            /// The entries of `node`, which must be a map: `what` names it and `expected` says what it holds.
            Fields map(const YAML::Node &node, int line, const std::string &what, const std::string &expected) const
            {
                if (!node.IsMap())
                {
                    fail(lineOf(node, line), what + ": expected " + expected + ", got " + describe(node));
                }
                Fields fields;
                fields.line = line;
                for (const auto &entry : node)
                {
                    const int key_line = lineOf(entry.first, line);
                    if (!entry.first.IsScalar())
                    {
                        fail(key_line, what + ": a key must be a name, got " + describe(entry.first));
                    }
                    fields.entries.push_back({ entry.first.Scalar(), key_line, entry.second });
                }
                return fields;
            }

            /// Every key of `fields` is one of `valid` and is given once. `nested` are the keys of the map
            /// under `nested_key` (origin: xyz, rpy), suggested for a key written one level too high.
            void checkKeys(const Fields &fields, const std::vector<std::string> &valid, const std::string &where, const std::string &nested_key = "",
                           const std::vector<std::string> &nested = {}) const
            {
                for (std::size_t k = 0; k < fields.entries.size(); ++k)
                {
                    const Field &f = fields.entries[k];
                    for (std::size_t i = 0; i < k; ++i)
                    {
                        if (fields.entries[i].key == f.key)
                        {
                            fail(f.line, "duplicate key '" + f.key + "' in " + where + " (first at line " + std::to_string(fields.entries[i].line) +
                                           "; a key is given once)");
                        }
                    }
                    if (std::find(valid.begin(), valid.end(), f.key) != valid.end())
                    {
                        continue;
                    }
                    std::string hint;
                    const std::vector<std::string> near = nearestNames(f.key, valid, 1);
                    const std::vector<std::string> near_nested = nearestNames(f.key, nested, 1);
                    if (!near.empty())
                    {
                        hint = "; did you mean '" + near.front() + "'?";
                    }
                    else if (std::find(nested.begin(), nested.end(), f.key) != nested.end() || !near_nested.empty())
                    {
                        const std::string key = near_nested.empty() ? f.key : near_nested.front();
                        hint = "; did you mean '" + nested_key + ": {" + key + ": ...}'?";
                    }
                    fail(f.line, "unknown key '" + f.key + "' in " + where + hint + " (valid keys: " + joinNames(valid) + ")");
                }
            }

            const Field &require(const Fields &fields, const std::string &key, const std::string &where) const
            {
                const Field *f = fields.find(key);
                if (f == nullptr)
                {
                    fail(fields.line, where + ": missing key '" + key + "'");
                }
                return *f;
            }

            /// The number `node` holds (at `line`); `label` names it in range messages ("mass", "velocity
            /// limit"), `range` is the accepted range (none: any finite number), `optional` whether the key may
            /// be left out.
            double number(const YAML::Node &node, int line, const std::string &where, const std::string &key, const std::string &label,
                          const NumberRange *range, bool optional = false) const
            {
                if (!node.IsScalar())
                {
                    fail(lineOf(node, line), where + ": key '" + key + "': expected a number, got " + describe(node));
                }
                const std::string &text = node.Scalar();
                double value = 0;
                const NumberText kind = parseNumber(text, value);
                if (kind == NumberText::not_a_number)
                {
                    fail(lineOf(node, line), where + ": key '" + key + "': expected a number, got '" + text + "'");
                }
                if (kind == NumberText::number && !std::isfinite(value))
                {
                    fail(lineOf(node, line), where + ": key '" + key + "': expected a finite number, got '" + text + "'");
                }
                if (range != nullptr && (kind == NumberText::out_of_range || !inRange(value, *range)))
                {
                    fail(lineOf(node, line), where + ": " + rangeProblem(label, *range, text, optional));
                }
                if (kind == NumberText::out_of_range)
                {
                    fail(lineOf(node, line), where + ": key '" + key + "': expected a finite number, got '" + text + "'");
                }
                return value;
            }

            double number(const Field &field, const std::string &where, const std::string &label, const NumberRange *range, bool optional = false) const
            {
                return number(field.value, field.line, where, field.key, label, range, optional);
            }

            template <int n>
            Eigen::Matrix<double, n, 1> numbers(const Field &field, const std::string &where, const std::string &label, const NumberRange *range) const
            {
                if (!field.value.IsSequence() || field.value.size() != n)
                {
                    fail(lineOf(field), where + ": key '" + field.key + "': expected a list of " + std::to_string(n) + " numbers, got " + describe(field.value));
                }
                Eigen::Matrix<double, n, 1> v;
                for (int k = 0; k < n; ++k)
                {
                    v(k) = number(field.value[k], lineOf(field), where, field.key, label, range);
                }
                return v;
            }

            std::string text(const Field &field, const std::string &where) const
            {
                if (!field.value.IsScalar() || field.value.Scalar().empty())
                {
                    fail(lineOf(field), where + ": key '" + field.key + "': expected a name, got " + describe(field.value));
                }
                return field.value.Scalar();
            }

            /// The pose under the key `origin` of `owner` (identity without it).
            template <class T>
            Motor<T> origin(const Fields &owner, const std::string &owner_where) const
            {
                const Field *o = owner.find("origin");
                if (o == nullptr)
                {
                    return Motor<T>();
                }
                const std::string where = "the origin of " + owner_where;
                const Fields f = map(o->value, o->line, owner_where + ": key 'origin'", "a map with 'xyz' and 'rpy'");
                checkKeys(f, { "xyz", "rpy" }, where);
                const NumberRange coordinate = coordinateRange(), angle = angleRange();
                const Field *x = f.find("xyz");
                const Field *r = f.find("rpy");
                const Eigen::Vector3d xyz = x ? numbers<3>(*x, where, "xyz", &coordinate) : Eigen::Vector3d::Zero();
                const Eigen::Vector3d rpy = r ? numbers<3>(*r, where, "rpy", &angle) : Eigen::Vector3d::Zero();
                // URDF: R = Rz(yaw) Ry(pitch) Rx(roll).
                const Eigen::Quaterniond q = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                             Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                             Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
                const Eigen::Quaternion<T> qt(T(q.w()), T(q.x()), T(q.y()), T(q.z()));
                return Motor<T>(Translator<T>(Eigen::Matrix<T, 3, 1>(T(xyz.x()), T(xyz.y()), T(xyz.z()))), Rotor<T>(qt));
            }

            const std::string &source() const
            {
                return source_;
            }

          private:
            std::string source_;
        };

        /// The keys of an origin, suggested for a key written beside it instead of in it (`rp:` in an inertial).
        inline const std::vector<std::string> &originKeys()
        {
            static const std::vector<std::string> keys = { "xyz", "rpy" };
            return keys;
        }

        /// One visual shape: `type` and its parameters (box: size [x, y, z]; cylinder: radius, length;
        /// sphere: radius; mesh: filename, optional scale [x, y, z]), each a number or a list of numbers.
        template <class T>
        LinkVisual<T> readVisual(const YAML::Node &visual, int line, const RobotFileReader &r, const std::string &where)
        {
            const Fields f = r.map(visual, line, where, "a map with 'type' and the parameters of the shape");
            LinkVisual<T> v;
            const Field &type = r.require(f, "type", where);
            v.type = r.text(type, where);
            // Expected parameters per type: name and count of numbers (0: a file name).
            static const std::map<std::string, std::vector<std::pair<std::string, int>>> expected = {
                { "box", { { "size", 3 } } },
                { "cylinder", { { "radius", 1 }, { "length", 1 } } },
                { "sphere", { { "radius", 1 } } },
                { "mesh", { { "filename", 0 }, { "scale", 3 } } },
            };
            const auto kind = expected.find(v.type);
            if (kind == expected.end())
            {
                r.fail(RobotFileReader::lineOf(type), where + ": key 'type': unknown type '" + v.type + "' (expected box, cylinder, sphere or mesh)");
            }
            std::vector<std::string> valid = { "type", "origin" };
            for (const auto &[key, count] : kind->second)
            {
                valid.push_back(key);
            }
            r.checkKeys(f, valid, where + " (a " + v.type + ")", "origin", originKeys());
            v.origin = r.origin<T>(f, where);
            const NumberRange size = sizeRange(), scale = scaleRange();
            for (const auto &[key, count] : kind->second)
            {
                const Field *field = f.find(key);
                if (field == nullptr)
                {
                    if (key != "scale")
                    {
                        r.fail(f.line, where + ": missing key '" + key + "' (a " + v.type + " needs it)");
                    }
                    continue;
                }
                const NumberRange *range = key == "scale" ? &scale : &size;
                if (count == 0)
                {
                    v.filename = r.text(*field, where);
                }
                else if (count == 1)
                {
                    v.parameters[key] = { T(r.number(*field, where, key, range)) };
                }
                else
                {
                    const Eigen::Vector3d x = r.numbers<3>(*field, where, key, range);
                    v.parameters[key] = { T(x.x()), T(x.y()), T(x.z()) };
                }
            }
            return v;
        }

        /// The inertia a loader keeps for `element` under `policy` (see InertiaPolicy): as given, balanced or
        /// dropped, with a warning `location: element: problem; what was done` appended to `warnings`; throws
        /// RobotFileError (`location: element: problem`) where the policy refuses it.
        template <class T>
        Inertia<T> applyInertiaPolicy(const Inertia<T> &inertia, InertiaPolicy policy, const std::string &location, const std::string &element,
                                      std::vector<std::string> &warnings)
        {
            using Severity = InertiaDiagnosis::Severity;
            const InertiaDiagnosis d = inertia.diagnose();
            if (d.severity == Severity::valid)
            {
                return inertia;
            }
            const std::string problem = location + ": " + element + ": " + d.problem;
            if (d.severity == Severity::invalid)
            {
                if (policy != InertiaPolicy::ignore)
                {
                    throw RobotFileError(problem);
                }
                warnings.push_back(problem + "; the link is loaded without inertia (inertia policy 'ignore': kinematics only)");
                return Inertia<T>();
            }
            switch (policy)
            {
                case InertiaPolicy::strict:
                    throw RobotFileError(problem + " (inertia policy 'strict'; the default 'warn' loads it with a warning, 'balance' balances it)");
                case InertiaPolicy::balance: {
                    const Inertia<T> balanced = inertia.balanced();
                    std::ostringstream s;
                    s << problem << "; balanced: each principal moment set to their mean " << valueOf(balanced.tensorAboutCenterOfMass()(0, 0))
                      << " (inertia policy 'balance')";
                    warnings.push_back(s.str());
                    return balanced;
                }
                case InertiaPolicy::warn:
                case InertiaPolicy::ignore:
                    break;
            }
            warnings.push_back(problem + "; loaded as written (inertia policy '" + toString(policy) + "'; 'strict' refuses it, 'balance' balances it)");
            return inertia;
        }

        /// A link's inertial block: mass, tensor about the centre of mass and the frame of both, under the
        /// inertia policy of `options`.
        template <class T>
        Inertia<T> readInertial(const Field &field, const RobotFileReader &r, const std::string &link, const RobotFileOptions &options,
                                std::vector<std::string> &warnings)
        {
            const std::string where = "the inertial of " + link;
            const Fields f = r.map(field.value, field.line, link + ": key 'inertial'", "a map with 'mass', 'inertia' and 'origin'");
            r.checkKeys(f, { "origin", "mass", "inertia" }, where, "origin", originKeys());
            const NumberRange mass_range = massRange(), inertia_range = inertiaRange();
            const double mass = r.number(r.require(f, "mass", where), where, "mass", &mass_range);
            const Eigen::Matrix<double, 6, 1> i = r.numbers<6>(r.require(f, "inertia", where), where, "inertia", &inertia_range);
            Eigen::Matrix<T, 3, 3> tensor;
            tensor << T(i(0)), T(i(1)), T(i(2)), T(i(1)), T(i(3)), T(i(4)), T(i(2)), T(i(4)), T(i(5));
            const Inertia<T> local(T(mass), Eigen::Matrix<T, 3, 1>::Zero(), tensor);
            const Inertia<T> inertia = local.transformed(r.origin<T>(f, where));
            return applyInertiaPolicy(inertia, options.inertia, r.source() + ":" + std::to_string(field.line), link, warnings);
        }

        /// The line of the first content of a second YAML document in `text` ("---" or "..." after content, then
        /// more content), 0 when it holds one document. Comments, blank lines and directives are no content.
        inline int secondDocumentLine(const std::string &text)
        {
            const auto marker = [](const std::string &line, const char *m) {
                return line.rfind(m, 0) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
            };
            const auto contentFrom = [](const std::string &line, std::size_t from) {
                const std::size_t at = line.find_first_not_of(" \t\r", from);
                return at != std::string::npos && line[at] != '#';
            };
            bool content = false, opened = false, separated = false;  // opened: a "---" started the first document
            int number = 0;
            std::istringstream in(text);
            std::string line;
            while (std::getline(in, line))
            {
                ++number;
                if (marker(line, "---") || marker(line, "..."))
                {
                    separated = separated || content || opened;
                    opened = opened || marker(line, "---");
                    if (marker(line, "---") && contentFrom(line, 3))
                    {
                        if (separated)
                        {
                            return number;
                        }
                        content = true;
                    }
                    continue;
                }
                if (!contentFrom(line, 0) || (!content && line[0] == '%'))
                {
                    continue;
                }
                if (separated)
                {
                    return number;
                }
                content = true;
            }
            return 0;
        }

        /// A joint's mimic block: {joint: master, multiplier: 1, offset: 0} (multiplier and offset optional).
        template <class T>
        JointMimic<T> readMimic(const Field &field, const RobotFileReader &r, const std::string &joint)
        {
            const std::string where = "the mimic of " + joint;
            const Fields f = r.map(field.value, field.line, joint + ": key 'mimic'", "a map with 'joint' and optional 'multiplier' and 'offset'");
            r.checkKeys(f, { "joint", "multiplier", "offset" }, where);
            JointMimic<T> mimic;
            mimic.joint = r.text(r.require(f, "joint", where), where);
            const NumberRange multiplier = mimicMultiplierRange(), offset = positionRange("rad or m");
            if (const Field *m = f.find("multiplier"))
            {
                mimic.multiplier = T(r.number(*m, where, "multiplier", &multiplier));
            }
            if (const Field *o = f.find("offset"))
            {
                mimic.offset = T(r.number(*o, where, "offset", &offset));
            }
            return mimic;
        }

        template <class T>
        System<T> readSystem(const YAML::Node &root, const RobotFileReader &r, const RobotFileOptions &options)
        {
            std::vector<std::string> warnings;
            const std::string file = "the robot file";
            const Fields top = r.map(root, 1, file, "a map with the keys 'links' and 'joints'");
            r.checkKeys(top, { "name", "links", "joints" }, file);
            const Field *system_name = top.find("name");
            System<T> system(system_name ? r.text(*system_name, file) : std::string("robot"));

            // Links, and the line of each for the errors that finalize() finds.
            const Field &links = r.require(top, "links", file);
            if (!links.value.IsSequence() || links.value.size() == 0)
            {
                r.fail(RobotFileReader::lineOf(links), "key 'links': expected a list of links (at least one), got " + RobotFileReader::describe(links.value));
            }
            std::map<std::string, int> link_lines, joint_lines;
            int index = 0;
            for (const YAML::Node &l : links.value)
            {
                const std::string entry = "link " + std::to_string(++index);
                const int line = RobotFileReader::lineOf(l, links.line);
                const Fields f = r.map(l, line, entry, "a map with the key 'name'");
                const std::string name = r.text(r.require(f, "name", entry), entry);
                const std::string where = "link '" + name + "'";
                r.checkKeys(f, { "name", "inertial", "visual" }, where);
                if (link_lines.count(name))
                {
                    r.fail(line, where + " is defined twice (first at line " + std::to_string(link_lines[name]) + ")");
                }
                Link<T> link(name);
                if (const Field *inertial = f.find("inertial"))
                {
                    link.setInertia(readInertial<T>(*inertial, r, where, options, warnings));
                }
                if (const Field *visual = f.find("visual"))
                {
                    if (visual->value.IsSequence())
                    {
                        int k = 0;
                        for (const YAML::Node &v : visual->value)
                        {
                            link.addVisual(readVisual<T>(v, RobotFileReader::lineOf(v, visual->line), r, "visual " + std::to_string(++k) + " of " + where));
                        }
                    }
                    else
                    {
                        link.addVisual(readVisual<T>(visual->value, visual->line, r, "the visual of " + where));
                    }
                }
                link_lines[name] = line;
                system.addLink(link);
            }

            const Field &joints = r.require(top, "joints", file);
            if (!joints.value.IsSequence())
            {
                r.fail(RobotFileReader::lineOf(joints), "key 'joints': expected a list of joints, got " + RobotFileReader::describe(joints.value));
            }
            index = 0;
            for (const YAML::Node &j : joints.value)
            {
                const std::string entry = "joint " + std::to_string(++index);
                const int line = RobotFileReader::lineOf(j, joints.line);
                const Fields f = r.map(j, line, entry, "a map with the keys 'name', 'type', 'parent' and 'child'");
                const std::string name = r.text(r.require(f, "name", entry), entry);
                const std::string where = "joint '" + name + "'";
                r.checkKeys(f, { "name", "type", "parent", "child", "origin", "axis", "limits", "mimic" }, where, "origin", originKeys());
                if (joint_lines.count(name))
                {
                    r.fail(line, where + " is defined twice (first at line " + std::to_string(joint_lines[name]) + ")");
                }
                const Field &type_field = r.require(f, "type", where);
                const std::string type = r.text(type_field, where);
                static const std::map<std::string, JointType> types = {
                    { "fixed", JointType::fixed },
                    { "revolute", JointType::revolute },
                    { "continuous", JointType::continuous },
                    { "prismatic", JointType::prismatic },
                };
                const auto t = types.find(type);
                if (t == types.end())
                {
                    r.fail(RobotFileReader::lineOf(type_field),
                           where + ": key 'type': unknown joint type '" + type + "' (expected fixed, revolute, continuous or prismatic)");
                }
                Joint<T> joint(name, t->second);
                joint.setParentLink(r.text(r.require(f, "parent", where), where));
                joint.setChildLink(r.text(r.require(f, "child", where), where));
                joint.setFrame(r.origin<T>(f, where));

                // The axis, normalised by setAxis; a fixed joint may keep an axis and limits, read and unused.
                const Field *axis = f.find("axis");
                if (axis == nullptr && joint.isMoving())
                {
                    r.fail(line, where + ": missing key 'axis' (a " + type + " joint turns about or slides along it)");
                }
                if (axis != nullptr)
                {
                    const Eigen::Vector3d a = r.numbers<3>(*axis, where, "axis", nullptr);
                    if (a.isZero(0))
                    {
                        r.fail(RobotFileReader::lineOf(*axis), where + ": the axis must be a non-zero finite vector, got (0, 0, 0)");
                    }
                    joint.setAxis(Eigen::Matrix<T, 3, 1>(T(a.x()), T(a.y()), T(a.z())));
                }

                // Limits: revolute and prismatic joints need lower and upper; a missing, empty or partial
                // 'limits' is one error.
                const bool bounded = t->second == JointType::revolute || t->second == JointType::prismatic;
                const std::string needed = " (a " + type + " joint needs limits: {lower: ..., upper: ...}; velocity and effort are optional)";
                const Field *limits_field = f.find("limits");
                JointLimits<T> limits;
                if (limits_field == nullptr)
                {
                    if (bounded)
                    {
                        r.fail(line, where + ": missing key 'limits'" + needed);
                    }
                }
                else
                {
                    const YAML::Node &value = limits_field->value;
                    if (bounded && !value.IsMap())
                    {
                        const std::string got = !value.IsDefined() || value.IsNull() ? "is empty" : value.IsSequence() ? "is a list" : "is '" + value.Scalar() + "'";
                        r.fail(limits_field->line, where + ": key 'limits' " + got + needed);
                    }
                    const std::string limits_where = "the limits of " + where;
                    const Fields l = r.map(value, limits_field->line, where + ": key 'limits'", "a map with lower, upper, velocity and effort");
                    r.checkKeys(l, { "lower", "upper", "velocity", "effort" }, limits_where);
                    const Field *lower = l.find("lower");
                    const Field *upper = l.find("upper");
                    if (bounded && (lower == nullptr || upper == nullptr))
                    {
                        const std::string missing = lower == nullptr && upper == nullptr ? "has no 'lower' and no 'upper'"
                                                    : lower == nullptr                   ? "has no 'lower'"
                                                                                         : "has no 'upper'";
                        r.fail(limits_field->line, where + ": key 'limits' " + missing + needed);
                    }
                    const NumberRange position = positionRange(t->second == JointType::prismatic ? "m" : "rad"), rate = rateRange();
                    if (lower != nullptr)
                    {
                        limits.lower = T(r.number(*lower, limits_where, "lower limit", &position, !bounded));
                    }
                    if (upper != nullptr)
                    {
                        limits.upper = T(r.number(*upper, limits_where, "upper limit", &position, !bounded));
                    }
                    if (const Field *velocity = l.find("velocity"))
                    {
                        limits.velocity = T(r.number(*velocity, limits_where, "velocity limit", &rate, true));
                    }
                    if (const Field *effort = l.find("effort"))
                    {
                        limits.effort = T(r.number(*effort, limits_where, "effort limit", &rate, true));
                    }
                }
                joint.setLimits(limits);
                if (const Field *mimic = f.find("mimic"))
                {
                    joint.setMimic(readMimic<T>(*mimic, r, where));
                }
                joint_lines[name] = line;
                system.addJoint(joint);
            }

            // What finalize() finds (a missing link, a cycle, lower above upper) is about a link or a joint:
            // the line is the one that defines it; about the system as a whole, the line of 'joints'.
            system.setInertiaPolicy(options.inertia);
            try
            {
                system.finalize();
            }
            catch (const SystemError &e)
            {
                int line = joints.line;
                const std::map<std::string, int> &lines = e.element() == SystemError::Element::joint ? joint_lines : link_lines;
                if (e.element() != SystemError::Element::system && lines.count(e.elementName()))
                {
                    line = lines.at(e.elementName());
                }
                r.fail(line, e.what());
            }
            for (std::string &w : warnings)
            {
                system.addWarning(std::move(w));
            }
            return system;
        }
    }  // namespace detail

    template <class T>
    System<T> loadSystemFromString(const std::string &yaml, const std::string &source, const RobotFileOptions &options)
    {
        const detail::RobotFileReader reader(source);
        // YAML::Load reads the first document only; YAML::LoadAll, which would find the others, never returns on
        // some inputs in yaml-cpp 0.7 (the one-byte file ","), so a second document is found in the text.
        YAML::Node document;
        try
        {
            document = YAML::Load(yaml);
        }
        catch (const YAML::Exception &e)
        {
            reader.fail(e.mark.line + 1, "not valid YAML: " + e.msg);
        }
        if (const int second = detail::secondDocumentLine(yaml); second > 0)
        {
            reader.fail(second, "a robot file is one YAML document; this is a second one");
        }
        try
        {
            return detail::readSystem<T>(document, reader, options);
        }
        catch (const YAML::Exception &e)
        {
            // Whatever yaml-cpp itself rejects while the file is read, with its position.
            reader.fail(e.mark.line + 1, "not a valid robot file: " + e.msg);
        }
    }

    template <class T>
    System<T> loadSystem(const std::string &path, const RobotFileOptions &options)
    {
        std::ifstream file(path);
        if (!file)
        {
            throw RobotFileError(path + ": cannot open the robot file");
        }
        std::stringstream content;
        content << file.rdbuf();
        return loadSystemFromString<T>(content.str(), path, options);
    }

}  // namespace gafro
