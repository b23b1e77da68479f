// What every harness checks beyond "no crash": a broken contract prints what was broken and aborts, which
// libFuzzer (and the replay tests) report as a failure with the input that broke it.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace gafro_fuzz
{
    [[noreturn]] inline void broken(const std::string &what)
    {
        std::fprintf(stderr, "contract broken: %s\n", what.c_str());
        std::abort();
    }

    inline void require(bool condition, const std::string &what)
    {
        if (!condition)
        {
            broken(what);
        }
    }

    inline bool startsWith(const std::string &text, const std::string &prefix)
    {
        return text.rfind(prefix, 0) == 0;
    }
}  // namespace gafro_fuzz
