// urdf_to_yaml [--inertia POLICY] [--srdf FILE] INPUT.urdf OUTPUT.yaml: converts a URDF robot description (and the
// group states of its SRDF) into gafro's robot file.
#include <filesystem>
#include <gafro/robot/SystemWriter.hxx>
#include <gafro/urdf.hpp>
#include <iostream>
#include <map>
#include <vector>

namespace
{
    const char *usage = "usage: urdf_to_yaml [--inertia warn|strict|balance|ignore] INPUT.urdf OUTPUT.yaml\n"
                        "       urdf_to_yaml [--inertia ...] --srdf FILE INPUT.urdf OUTPUT.yaml\n"
                        "Converts a URDF robot description into gafro's YAML robot file (gafro/robots/README.md): fixed,\n"
                        "revolute, continuous and prismatic joints with their limits, mimic joints as followers, inertias,\n"
                        "visual shapes. --inertia chooses what happens to an inertia tensor that breaks positive\n"
                        "semi-definiteness or the triangle inequality slightly: warn (the default: written as it is, with a\n"
                        "warning), strict (an error), balance (its principal moments set to their mean), ignore (any invalid\n"
                        "tensor dropped: for kinematics only). The group states of an SRDF (MoveIt's named poses: --srdf FILE,\n"
                        "else INPUT.srdf beside INPUT.urdf when there is one) become the file's named configurations.\n"
                        "Exit status: 0 written, 1 the input was refused, 2 usage.\n";
}  // namespace

int main(int argc, char **argv)
{
    const std::map<std::string, gafro::InertiaPolicy> policies = {
        { "warn", gafro::InertiaPolicy::warn },
        { "strict", gafro::InertiaPolicy::strict },
        { "balance", gafro::InertiaPolicy::balance },
        { "ignore", gafro::InertiaPolicy::ignore },
    };
    gafro::RobotFileOptions options;
    std::string srdf;
    std::vector<std::string> files;
    for (int k = 1; k < argc; ++k)
    {
        const std::string argument = argv[k];
        if (argument == "--help" || argument == "-h")
        {
            std::cout << usage;
            return 0;
        }
        if (argument == "--inertia")
        {
            const auto policy = k + 1 < argc ? policies.find(argv[k + 1]) : policies.end();
            if (policy == policies.end())
            {
                std::cerr << "urdf_to_yaml: --inertia takes warn, strict, balance or ignore\n" << usage;
                return 2;
            }
            options.inertia = policy->second;
            ++k;
            continue;
        }
        if (argument == "--srdf")
        {
            if (k + 1 >= argc)
            {
                std::cerr << "urdf_to_yaml: --srdf takes a file\n" << usage;
                return 2;
            }
            srdf = argv[++k];
            continue;
        }
        files.push_back(argument);
    }
    if (files.size() != 2)
    {
        std::cerr << usage;
        return 2;
    }
    const std::string &input = files[0], &output = files[1];
    try
    {
        gafro::System<double> system = gafro::loadSystemFromUrdf<double>(input, options);
        if (const std::filesystem::path beside = std::filesystem::path(input).replace_extension(".srdf");
            srdf.empty() && std::filesystem::is_regular_file(beside))
        {
            srdf = beside.string();
        }
        std::string sources = std::filesystem::path(input).filename().string();
        if (!srdf.empty())
        {
            gafro::addNamedConfigurationsFromSrdf(system, srdf);
            sources += " and " + std::filesystem::path(srdf).filename().string();
        }
        for (const std::string &warning : system.getWarnings())
        {
            std::cerr << "urdf_to_yaml: warning: " << warning << "\n";
        }
        gafro::saveSystem(system, output, "Generated from " + sources + " by urdf_to_yaml (gafro_ros).");
        const std::size_t moving = system.getMovingJointNames().size();
        std::cout << "urdf_to_yaml: wrote " << output << ": robot '" << system.getName() << "', " << system.getLinks().size() << " links, "
                  << system.getJoints().size() << " joints (" << moving << " moving, " << moving - static_cast<std::size_t>(system.getDoF())
                  << " of them followers), root link '" << system.getRootLink() << "', " << system.getNamedConfigurations().size()
                  << (system.getNamedConfigurations().size() == 1 ? " named configuration\n" : " named configurations\n");
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "urdf_to_yaml: " << e.what() << "\n";
        return 1;
    }
}
