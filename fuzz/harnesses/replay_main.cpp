// Runs a harness over files and directories of inputs (a corpus, regression files) without libFuzzer: the
// replay the test command runs, and a way to reproduce one input under a debugger.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

int main(int argc, char **argv)
{
    std::vector<std::filesystem::path> inputs;
    for (int k = 1; k < argc; ++k)
    {
        const std::filesystem::path p(argv[k]);
        if (std::filesystem::is_directory(p))
        {
            for (const auto &e : std::filesystem::recursive_directory_iterator(p))
            {
                if (e.is_regular_file())
                {
                    inputs.push_back(e.path());
                }
            }
        }
        else
        {
            inputs.push_back(p);
        }
    }
    for (const auto &p : inputs)
    {
        std::ifstream in(p, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "%s\n", p.c_str());
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
    }
    std::printf("%zu inputs replayed\n", inputs.size());
    return 0;
}
