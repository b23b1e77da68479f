// urdf_to_yaml INPUT.urdf OUTPUT.yaml: converts a URDF robot description into gafro's robot file.
#include <filesystem>
#include <gafro/robot/SystemWriter.hxx>
#include <gafro/urdf.hpp>
#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: urdf_to_yaml INPUT.urdf OUTPUT.yaml\n"
                     "Converts a URDF robot description into gafro's YAML robot file (gafro/robots/README.md): fixed,\n"
                     "revolute, continuous and prismatic joints with their limits, inertias, visual shapes.\n";
        return 2;
    }
    const std::string input = argv[1], output = argv[2];
    try
    {
        const gafro::System<double> system = gafro::loadSystemFromUrdf<double>(input);
        const std::string name = std::filesystem::path(input).filename().string();
        gafro::saveSystem(system, output, "Generated from " + name + " by urdf_to_yaml (gafro_ros).");
        int moving = 0;
        for (const auto &joint : system.getJoints())
        {
            moving += joint.isMoving() ? 1 : 0;
        }
        std::cout << "urdf_to_yaml: wrote " << output << ": robot '" << system.getName() << "', " << system.getLinks().size() << " links, "
                  << system.getJoints().size() << " joints (" << moving << " moving), root link '" << system.getRootLink() << "'\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "urdf_to_yaml: " << e.what() << "\n";
        return 1;
    }
}
