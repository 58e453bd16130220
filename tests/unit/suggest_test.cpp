// "Did you mean": the distance, and which words count as typos of which.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "util/suggest.h"

namespace hart {
namespace {

TEST(Suggest, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("render", "render"), 0u);
    EXPECT_EQ(editDistance("rendr", "render"), 1u);  // insertion
    EXPECT_EQ(editDistance("renderr", "render"), 1u); // deletion
    EXPECT_EQ(editDistance("rander", "render"), 1u); // substitution
    EXPECT_EQ(editDistance("rednre", "render"), 2u); // two swaps
    EXPECT_EQ(editDistance("heigth", "height"), 1u); // one swap
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("bench", "render"), 4u); // b/r, c/d, h/e substituted, r inserted
}

TEST(Suggest, ClosestNameTakesATypoAndRefusesAStranger) {
    const std::vector<std::string> flags{"--shading", "--stats", "--width", "--height", "--warmup"};
    EXPECT_EQ(closestName("--shadng", flags), "--shading");
    EXPECT_EQ(closestName("--widht", flags), "--width");
    EXPECT_EQ(closestName("--colour", flags), "");
    EXPECT_EQ(closestName("", flags), "");
    // A unique prefix is a name typed short; a prefix of two is no answer.
    EXPECT_EQ(closestName("--shad", flags), "--shading");
    EXPECT_EQ(closestName("--s", flags), "");
}

TEST(Suggest, ShortWordsAllowOneEditAndTiesGiveNone) {
    const std::vector<std::string> words{"box", "bvh", "fox"};
    EXPECT_EQ(closestName("bx", words), "box");
    EXPECT_EQ(closestName("bo", words), "box"); // one insertion; too short to count as a prefix
    EXPECT_EQ(closestName("gox", words), "");   // box and fox: a tie
    EXPECT_EQ(closestName("xyz", words), "");
}

TEST(Suggest, DidYouMeanIsEmptyWithoutACandidate) {
    const std::vector<std::string> words{"close", "normal"};
    EXPECT_EQ(didYouMean("clse", words), " (did you mean close?)");
    EXPECT_EQ(didYouMean("top", words), "");
}

} // namespace
} // namespace hart
