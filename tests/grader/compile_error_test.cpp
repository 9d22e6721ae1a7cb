// The compiler's first error as a scene shows it (grader/src/batch/module_recipe.cpp):
// the student's own file first, a header's error only when the student's file has none.
#include "shadelab/grader/module_recipe.h"

#include <gtest/gtest.h>

using shadelab::grader::firstCompilerError;

TEST(CompileErrors, TheStudentsOwnFileComesFirst) {
  const std::string output =
      "In file included from 02_lighting/lighting.cpp:2:\n"
      "/usr/include/GL/gl.h:102:1: error: storage class specified for parameter 'parameter'\n"
      "02_lighting/lighting.cpp:1:12: error: expected ')' at end of input\n";
  EXPECT_EQ(firstCompilerError(output), "02_lighting/lighting.cpp:1:12: error: expected ')' at end of input");
}

TEST(CompileErrors, AHeadersErrorWhenTheStudentsFileHasNone) {
  EXPECT_EQ(firstCompilerError("In file included from a.cpp:1:\n/usr/include/x.h:3:1: error: boom\n"),
            "/usr/include/x.h:3:1: error: boom");
  EXPECT_EQ(firstCompilerError("a.cpp:4:2: fatal error: missing.h: No such file or directory\n"),
            "a.cpp:4:2: fatal error: missing.h: No such file or directory");
}

TEST(CompileErrors, NoErrorLineGivesTheFirstLineOrSaysSo) {
  EXPECT_EQ(firstCompilerError("\ncc1plus: out of memory\n"), "cc1plus: out of memory");
  EXPECT_EQ(firstCompilerError(""), "the compiler failed without a message");
}
