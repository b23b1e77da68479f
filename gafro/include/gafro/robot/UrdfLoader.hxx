// Reading URDF robot descriptions for every scalar type (the reader is compiled in gafro::io, for double).
#pragma once

#include <gafro/robot/System.hxx>
#include <gafro/robot/UrdfLoader.hpp>

namespace gafro
{
    template <class T>
    System<T> loadSystemFromUrdfString(const std::string &xml, const std::string &source, const RobotFileOptions &options)
    {
        return loadSystemFromUrdfString<double>(xml, source, options).template cast<T>();
    }

    template <class T>
    System<T> loadSystemFromUrdf(const std::string &path, const RobotFileOptions &options)
    {
        return loadSystemFromUrdf<double>(path, options).template cast<T>();
    }

}  // namespace gafro
