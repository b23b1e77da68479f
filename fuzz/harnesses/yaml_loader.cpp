// libFuzzer harness: gafro::loadSystemFromString (the YAML robot file reader) on arbitrary bytes.
#include "robot_contract.hpp"

#include <gafro/robot/SystemLoader.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    for (const gafro::InertiaPolicy policy : { gafro::InertiaPolicy::warn, gafro::InertiaPolicy::ignore })
    {
        gafro::RobotFileOptions options;
        options.inertia = policy;
        try
        {
            gafro_fuzz::checkAcceptedSystem(gafro::loadSystemFromString<double>(text, "fuzz.yaml", options));
        }
        catch (const gafro::RobotFileError &e)
        {
            gafro_fuzz::checkRefusal(e, "fuzz\\.yaml");
        }
    }
    return 0;
}
