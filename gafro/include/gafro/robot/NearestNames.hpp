// Nearest names by edit distance, for messages about a name that does not exist: a key of a robot file
// ("did you mean 'inertial'?") or a joint or link named in a call ("nearest: panda_joint7, ...").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gafro
{
    /// The optimal-string-alignment (Damerau-Levenshtein) distance: the fewest insertions, deletions,
    /// substitutions and swaps of two adjacent characters that turn `a` into `b`.
    std::size_t editDistance(std::string_view a, std::string_view b);

    /// Whether `candidate` is close enough to `name` to be suggested for it: within an edit distance of
    /// max(2, length / 3), the length being the longer of the two (a typo, not another word).
    bool isCloseName(std::string_view name, std::string_view candidate);

    /// Up to `count` of `candidates` nearest to `name`, nearest first; ties go to the candidate whose
    /// characters are nearest in value, position by position (joint8: joint7 before joint1), then to the
    /// earlier one.
    /// With `close_only`, only candidates for which isCloseName holds.
    std::vector<std::string> nearestNames(std::string_view name, const std::vector<std::string> &candidates, std::size_t count = 3,
                                          bool close_only = true);

    /// The names joined by ", ".
    std::string joinNames(const std::vector<std::string> &names);

    /// "no <kind> '<name>'" followed by the nearest of `candidates` ("; nearest: a, b, c"), or, when none is
    /// close, by a few of them ("; the joints are: a, b, c, ... (12 in all)"). `kinds` is the plural.
    std::string unknownNameMessage(const std::string &kind, const std::string &kinds, const std::string &name,
                                   const std::vector<std::string> &candidates);

}  // namespace gafro
