// Reading robot files: the shipped robots' directory, and the loaders for every scalar type.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hpp>
#include <string>
#include <vector>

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

    // The readers are compiled once, for double, in gafro::io; other scalar types (float, an automatic-differentiation
    // scalar) read in double and convert (System::cast), so that a file means the same system in every type.
    template <class T>
    System<T> loadSystemFromString(const std::string &yaml, const std::string &source, const RobotFileOptions &options)
    {
        return loadSystemFromString<double>(yaml, source, options).template cast<T>();
    }

    template <class T>
    System<T> loadSystem(const std::string &path, const RobotFileOptions &options)
    {
        return loadSystem<double>(path, options).template cast<T>();
    }

}  // namespace gafro
