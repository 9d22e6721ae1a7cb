// EX2.11-EX2.15 and EX2.17, the GL track: only that the table has every entry.
#include "lighting_support.h"

namespace shadelab::lighting_test {
namespace {

// EX2.11-EX2.15 and EX2.17 issue GL calls and need a context; the scene grading covers
// them. Here only the table is checked.
UNIT_TABLE_TEST(EX2_GL_table, ex02, SHADELAB_EX02_FUNCTIONS)

}  // namespace
}  // namespace shadelab::lighting_test
