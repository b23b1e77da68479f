#pragma once

#include <algorithm>
#include <cstdlib>
#include <gafro/robot/NearestNames.hpp>
#include <numeric>

namespace gafro
{
    inline std::size_t editDistance(std::string_view a, std::string_view b)
    {
        // Three rows of the dynamic programme: the swap of adjacent characters looks two rows back.
        const std::size_t n = b.size();
        std::vector<std::size_t> before(n + 1), previous(n + 1), current(n + 1);
        std::iota(previous.begin(), previous.end(), std::size_t(0));
        for (std::size_t i = 1; i <= a.size(); ++i)
        {
            current[0] = i;
            for (std::size_t j = 1; j <= n; ++j)
            {
                const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
                current[j] = std::min({ previous[j] + 1, current[j - 1] + 1, substitution });
                if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                {
                    current[j] = std::min(current[j], before[j - 2] + 1);
                }
            }
            std::swap(before, previous);
            std::swap(previous, current);
        }
        return previous[n];
    }

    inline bool isCloseName(std::string_view name, std::string_view candidate)
    {
        const std::size_t length = std::max(name.size(), candidate.size());
        return editDistance(name, candidate) <= std::max<std::size_t>(2, length / 3);
    }

    inline std::vector<std::string> nearestNames(std::string_view name, const std::vector<std::string> &candidates, std::size_t count, bool close_only)
    {
        struct Ranked
        {
            std::size_t distance;
            int character_gap;  // the sum of the differences of the characters, position by position
            std::size_t index;
        };
        std::vector<Ranked> ranked;
        for (std::size_t k = 0; k < candidates.size(); ++k)
        {
            const std::string &c = candidates[k];
            if (c == name || (close_only && !isCloseName(name, c)))
            {
                continue;
            }
            int gap = 0;
            for (std::size_t i = 0; i < name.size() && i < c.size(); ++i)
            {
                gap += std::abs(int(name[i]) - int(c[i]));
            }
            ranked.push_back({ editDistance(name, c), gap, k });
        }
        std::sort(ranked.begin(), ranked.end(), [](const Ranked &x, const Ranked &y) {
            return x.distance != y.distance ? x.distance < y.distance : x.character_gap != y.character_gap ? x.character_gap < y.character_gap : x.index < y.index;
        });
        std::vector<std::string> out;
        for (std::size_t k = 0; k < ranked.size() && k < count; ++k)
        {
            out.push_back(candidates[ranked[k].index]);
        }
        return out;
    }

    inline std::string joinNames(const std::vector<std::string> &names)
    {
        std::string s;
        for (const std::string &n : names)
        {
            s += (s.empty() ? "" : ", ") + n;
        }
        return s;
    }

    inline std::string unknownNameMessage(const std::string &kind, const std::string &kinds, const std::string &name,
                                          const std::vector<std::string> &candidates)
    {
        const std::string head = "no " + kind + " '" + name + "'";
        if (candidates.empty())
        {
            return head + " (there are no " + kinds + ")";
        }
        const std::vector<std::string> nearest = nearestNames(name, candidates);
        if (!nearest.empty())
        {
            return head + "; nearest: " + joinNames(nearest);
        }
        // Nothing close: a few of the names, so that the reader sees what they look like.
        constexpr std::size_t shown = 8;
        std::vector<std::string> some(candidates.begin(), candidates.begin() + std::min(shown, candidates.size()));
        return head + "; the " + kinds + " are: " + joinNames(some) +
               (candidates.size() > shown ? ", ... (" + std::to_string(candidates.size()) + " in all)" : "");
    }

}  // namespace gafro
