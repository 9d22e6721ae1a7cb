// Look-alikes: two known mistakes that render a scene the same (within its
// tolerance), so that scene alone cannot tell which one a student made; and a
// scene that can (docs/mistakes.md, "Look-alikes"). Read from the stored
// mistake images (refs/mistakes/), which exist exactly where a mistake fails.
#pragma once

#include "shadelab/grader/catalogue.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace shadelab::grader {

// A scene one of the two mistakes fails and the other does not, else one
// both fail differently, public scenes first; "" when none does.
std::string sceneTellingApart(const std::string& a, const std::string& b, const std::vector<SceneEntry>& entries);

struct LookAlikePair {
  std::string a, b;                   // mistake names, a < b
  std::vector<std::string> alike_on;  // scene ids where their images are the same
  std::string told_apart_by;          // sceneTellingApart's answer
};

// Every pair of mistakes with the same image on some scene of `root`
// (held-out scenes included), in name order.
std::vector<LookAlikePair> findLookAlikes(const std::filesystem::path& root);

// `shadelab refs lookalikes`: the pairs as docs/mistakes.md's table rows.
int printLookAlikes(const std::filesystem::path& root, std::ostream& out);

}  // namespace shadelab::grader
