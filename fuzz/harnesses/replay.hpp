// Replays every file under the given directories through the harness compiled into the same program (the test
// suites include one harness each): the corpus and the regression inputs, as the test command runs them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace gafro_fuzz
{
    /// The number of inputs replayed (a broken contract aborts the program, naming it).
    inline std::size_t replay(const std::vector<std::filesystem::path> &directories)
    {
        std::size_t count = 0;
        for (const auto &directory : directories)
        {
            if (!std::filesystem::is_directory(directory))
            {
                continue;
            }
            for (const auto &entry : std::filesystem::recursive_directory_iterator(directory))
            {
                if (!entry.is_regular_file() || entry.path().filename().string()[0] == '.')
                {
                    continue;
                }
                std::ifstream in(entry.path(), std::ios::binary);
                const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
                LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
                ++count;
            }
        }
        return count;
    }
}  // namespace gafro_fuzz

/// A GoogleTest case replaying the corpus and the regression inputs of `target` (a string literal) through the harness
/// compiled into the suite, in GAFRO_FUZZ_DIRECTORY (skipped when the suite is built without the repository's fuzz/).
#define GAFRO_FUZZ_REPLAY_TEST(name, target)                                                                                  \
    TEST(FuzzReplay, name)                                                                                                    \
    {                                                                                                                         \
        const std::filesystem::path fuzz(GAFRO_FUZZ_DIRECTORY);                                                               \
        if (!std::filesystem::is_directory(fuzz))                                                                             \
        {                                                                                                                     \
            GTEST_SKIP() << "no fuzz directory beside the package (" << fuzz << ")";                                          \
        }                                                                                                                     \
        const std::size_t inputs = gafro_fuzz::replay({ fuzz / "corpus" / target, fuzz / "regressions" / target });           \
        EXPECT_GT(inputs, 0u) << "no input of " << target << " was replayed";                                                 \
        std::printf("[ REPLAYED ] %zu inputs of %s\n", inputs, target);                                                       \
    }
