// The checks and the reader shared by the robot-file readers (YAML and URDF): accepted ranges, numbers as
// written, and the reader that turns a problem into a RobotFileError naming file and line. Private to gafro::io.
#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gafro/gafro.hpp>
#include <gafro/robot/NearestNames.hxx>
#include <gafro/robot/RobotFileLimits.hpp>
#include <gafro/robot/System.hpp>
#include <gafro/robot/SystemLoader.hpp>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace gafro
{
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

            double number(const Field &field, const std::string &where, const std::string &label, const NumberRange *range,
                          bool optional = false) const
            {
                return number(field.value, field.line, where, field.key, label, range, optional);
            }

            template <int n>
            Eigen::Matrix<double, n, 1> numbers(const Field &field, const std::string &where, const std::string &label,
                                                const NumberRange *range) const
            {
                if (!field.value.IsSequence() || field.value.size() != n)
                {
                    fail(lineOf(field),
                         where + ": key '" + field.key + "': expected a list of " + std::to_string(n) + " numbers, got " + describe(field.value));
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
            warnings.push_back(problem + "; loaded as written (inertia policy '" + toString(policy) +
                               "'; 'strict' refuses it, 'balance' balances it)");
            return inertia;
        }

        /// The whole text of a file; RobotFileError "path: cannot open the <what>" when it cannot be read.
        inline std::string fileText(const std::string &path, const char *what)
        {
            std::ifstream file(path);
            if (!file)
            {
                throw RobotFileError(path + ": cannot open the " + what);
            }
            std::stringstream content;
            content << file.rdbuf();
            return content.str();
        }
    }  // namespace detail

}  // namespace gafro
