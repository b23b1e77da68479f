// Writing robot files for every scalar type (the writer is compiled in gafro::io, for double).
#pragma once

#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemWriter.hpp>

namespace gafro
{
    template <class T>
    std::string toRobotFile(const System<T> &system, const std::string &comment)
    {
        return toRobotFile<double>(system.template cast<double>(), comment);
    }

    template <class T>
    void saveSystem(const System<T> &system, const std::string &path, const std::string &comment)
    {
        saveSystem<double>(system.template cast<double>(), path, comment);
    }

}  // namespace gafro
