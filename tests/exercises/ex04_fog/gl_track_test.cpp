// EX4.4, the GL track: only that the table has every entry.
#include "fog_support.h"

namespace shadelab::fog_test {
namespace {

// EX4.4 issues GL calls and needs a context; the scene grading covers it
// (fog_*_gl scenes). Here only the table is checked.
UNIT_TABLE_TEST(EX4_GL_table, ex04, SHADELAB_EX04_FUNCTIONS)

}  // namespace
}  // namespace shadelab::fog_test
