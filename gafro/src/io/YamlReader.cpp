// The YAML robot-file reader of gafro::io (schema: gafro/robots/README.md).
#include "RobotFileReader.hpp"

#include <fstream>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hxx>

namespace gafro
{
    namespace detail
    {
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

    template <>
    System<double> loadSystemFromString<double>(const std::string &yaml, const std::string &source, const RobotFileOptions &options)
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
            return detail::readSystem<double>(document, reader, options);
        }
        catch (const YAML::Exception &e)
        {
            // Whatever yaml-cpp itself rejects while the file is read, with its position.
            reader.fail(e.mark.line + 1, "not a valid robot file: " + e.msg);
        }
    }

    template <>
    System<double> loadSystem<double>(const std::string &path, const RobotFileOptions &options)
    {
        std::ifstream file(path);
        if (!file)
        {
            throw RobotFileError(path + ": cannot open the robot file");
        }
        std::stringstream content;
        content << file.rdbuf();
        return loadSystemFromString<double>(content.str(), path, options);
    }

}  // namespace gafro
