// The materials practical in the viewer (docs/viewer.md, "Looks"): a material
// tried with the sliders, written into the student's lookMaterial (EX2.18) as
// the `return` of its look's case, so that the file, not the viewer, holds
// the answer the grader grades.
#pragma once

#include "shadelab/api/lighting_types.h"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace shadelab::viewer {

class LookSourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `return {{ambient}, {diffuse}, {specular}, {emission}, shininess};` with
// each value as a shortest float literal, so the file reads back the very
// material tried.
std::string lookReturnStatement(const Material& material);

// `source` with the statement of `case MaterialLook::<Look>:` (a `break;` or a
// single `return ...;`, as the stub and this function write them) replaced by
// lookReturnStatement(material). Anything else there (code of the student's
// own) is left alone: LookSourceError says which look and what to paste.
std::string withLookWritten(const std::string& source, MaterialLook look, const Material& material);

// withLookWritten on a file, rewritten whole (atomically) or not at all.
void writeLookInto(const std::filesystem::path& file, MaterialLook look, const Material& material);

}  // namespace shadelab::viewer
