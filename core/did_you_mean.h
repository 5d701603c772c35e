#pragma once

#include <string>
#include <vector>

namespace lander {

// the closest of the candidates to a misspelt word, or "" when none is close (edit distance above
// a third of the word's length): the suggestion in "unknown key 'sise_x' (did you mean size_x?)"
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace lander
