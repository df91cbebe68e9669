// "Did you mean": the candidate closest to a misspelt word, for the kj command's messages.
#pragma once

#include <string>
#include <vector>

namespace kjcli {

// The candidate within a few edits of `word` (a third of its length, at least two; a swap of
// neighbours counts once), the closest first; "" if none is that close.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

// "; did you mean 'X'?" for the closest candidate, or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

// "a, b and c"
std::string listed(const std::vector<std::string>& names);

}  // namespace kjcli
