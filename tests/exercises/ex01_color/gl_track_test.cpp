// EX1.1-EX1.4, the GL track: only that the table has every entry.
#include "color_support.h"

namespace shadelab::color_test {
namespace {

// EX1.1-EX1.4 issue GL calls and need a context; the scene grading covers
// them. Here only the table is checked.
UNIT_TABLE_TEST(EX1_GL_table, ex01, SHADELAB_EX01_FUNCTIONS)

}  // namespace
}  // namespace shadelab::color_test
