// libFuzzer harness: gafro::loadSystemFromUrdfString (the URDF reader) on arbitrary bytes, with and without
// soft limits and under two inertia policies.
#include "robot_contract.hpp"

#include <gafro/urdf.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    for (int variant = 0; variant < 2; ++variant)
    {
        gafro::RobotFileOptions options;
        options.inertia = variant == 0 ? gafro::InertiaPolicy::warn : gafro::InertiaPolicy::ignore;
        options.soft_limits = variant == 1;
        try
        {
            gafro_fuzz::checkAcceptedSystem(gafro::loadSystemFromUrdfString<double>(text, "fuzz.urdf", options));
        }
        catch (const gafro::RobotFileError &e)
        {
            gafro_fuzz::checkRefusal(e, "fuzz\\.urdf");
        }
    }
    return 0;
}
