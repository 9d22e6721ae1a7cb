// EX3.12-EX3.15, EX3.18 and EX3.21, the GL track: only that the table has every entry.
#include "texture_support.h"

namespace shadelab::texture_test {
namespace {

// EX3.12-EX3.15, EX3.18 and EX3.21 issue GL calls and need a context; the scene grading covers
// them. Here only the table is checked.
UNIT_TABLE_TEST(EX3_GL_table, ex03, SHADELAB_EX03_FUNCTIONS)

}  // namespace
}  // namespace shadelab::texture_test
