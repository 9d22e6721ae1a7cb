// Student ids, their printable form, discovery of a submissions folder, and
// the gradebook's CSV (grader/src/batch/{submission,printable,gradebook}.cpp).
#include "batch/gradebook.h"
#include "batch/printable.h"
#include "batch/submission.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace shadelab::grader::detail;

TEST(StudentId, ControlCharactersAndLeadingDotsOrDashesAreRefused) {
  const std::pair<std::string, std::string> refused[] = {
      {"", "the name is empty"},
      {".hidden", "the name starts with '.'"},
      {"..", "the name starts with '.'"},
      {"-rf", "the name starts with '-'"},
      {"alice\nbatch: bob (1/1, ETA 0 s): graded, 100.00/100.00 points", "the name holds a line feed (\\n)"},
      {"alice\r", "the name holds a carriage return (\\r)"},
      {"a\tb", "the name holds a tab (\\t)"},
      {"a\x1b[2Jb", "the name holds the control character \\x1B"},
      {std::string("a\0b", 3), "the name holds the control character \\x00"},
      {"a\x7f", "the name holds the control character \\x7F"},
      {"caf\xe9", "the name holds the byte \\xE9, which is not UTF-8"},
      {"\xc0\xaf", "the name holds the byte \\xC0, which is not UTF-8"},  // an overlong '/'
      {"a\u202eb", "the name holds the invisible control character U+202E"},
      {"a\u0085b", "the name holds the invisible control character U+0085"},
  };
  for (const auto& [id, why] : refused) EXPECT_EQ(refusedIdReason(id), why) << printable(id);
  for (const std::string id : {"alice", "Zoë_Ünal", "o'brien", "a b", "a,b", "=1+1", "x-1", "学生", "a.b"})
    EXPECT_EQ(refusedIdReason(id), "") << id;
}

TEST(Printable, EscapesWhatCouldRewriteALine) {
  EXPECT_EQ(printable("alice"), "alice");
  EXPECT_EQ(printable("Zoë"), "Zoë");
  EXPECT_EQ(printable("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(printable("\x1b[31m"), "\\x1B[31m");
  EXPECT_EQ(printable("a\\nb"), "a\\\\nb") << "a backslash is escaped, so no escape is ambiguous";
  EXPECT_EQ(printable("\xff\xc3("), "\\xFF\\xC3(");
  EXPECT_EQ(printable("a\u202eb"), "a\\u{202E}b");
  for (unsigned c = 0; c < 0x20; ++c)
    EXPECT_EQ(printable(std::string(1, char(c))).find_first_of(std::string("\0\r\n\x1b", 4)), std::string::npos) << c;
}

TEST(Gradebook, FieldsAreQuotedAndFormulasNeutralised) {
  EXPECT_EQ(csvField("alice"), "alice");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csvField("=HYPERLINK(\"http://x\")"), "\"'=HYPERLINK(\"\"http://x\"\")\"");
  EXPECT_EQ(csvField("+1"), "'+1");
  EXPECT_EQ(csvField("-1"), "'-1");
  EXPECT_EQ(csvField("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(csvField("\tx"), "'\tx");
  EXPECT_EQ(csvField("\rx"), "\"'\rx\"");
  EXPECT_EQ(csvField("a=b"), "a=b") << "only a leading character starts a formula";
}

TEST(Gradebook, GradedAndNotGradedRowsSortedWithLfLineEnds) {
  std::vector<GradebookRow> rows;
  rows.push_back({"zed", "graded", true, {{"01_color", {3, 4}}, {"02_lighting", {1, 2}}}, 4, 6, "00ff"});
  rows.push_back({"amy", "compile error", true, {{"01_color", {0, 4}}}, 0, 4, "abcd"});
  rows.push_back({printable("-rf"), "refused: the name starts with '-'", false, {}, 0, 0, ""});
  rows.push_back({printable("evil\nx"), "refused: the name holds a line feed (\\n)", false, {}, 0, 0, ""});
  const std::string csv = gradebookCsv(rows);
  EXPECT_EQ(csv,
            "student,status,01_color,01_color_max,02_lighting,02_lighting_max,total,max_total,submission_hash\n"
            "'-rf,refused: the name starts with '-',,,,,,,\n"
            "amy,compile error,0.00,4.00,0,0,0.00,4.00,abcd\n"
            "evil\\nx,refused: the name holds a line feed (\\n),,,,,,,\n"
            "zed,graded,3.00,4.00,1.00,2.00,4.00,6.00,00ff\n");
  EXPECT_EQ(csv.find('\r'), std::string::npos);
}

TEST(Discovery, RefusedAndOtherEntriesAreListedNotGraded) {
  const fs::path dir = fs::temp_directory_path() / ("shadelab-discovery-" + std::to_string(getpid()));
  fs::remove_all(dir);
  for (const std::string folder : {"alice", ".hidden", "evil\nbatch: forged", "-rf"}) fs::create_directories(dir / folder);
  for (const std::string file : {"bob.zip", "carol.tar.gz", "dan.tgz", "erin.tar", "README.txt", "-x.zip", ".zip"})
    std::ofstream(dir / file) << "";
  const auto found = discoverSubmissions(dir);
  std::vector<std::pair<std::string, std::string>> got;
  for (const auto& s : found) got.emplace_back(printable(s.id), s.refused);
  const std::string rename_folder = "; rename the folder (letters, digits, '_' and '-' are safe)";
  const std::string rename_file = "; rename the file (letters, digits, '_' and '-' are safe)";
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"-rf", "refused: the name starts with '-'" + rename_folder},
      {"-x", "refused: the name starts with '-'" + rename_file},
      {".hidden", "refused: the name starts with '.'" + rename_folder},
      {".zip", "refused: the name starts with '.'" + rename_file},
      {"README.txt", "not graded: not a folder or a .zip, .tar, .tar.gz or .tgz file"},
      {"alice", ""},
      {"bob", ""},
      {"carol", ""},
      {"dan", ""},
      {"erin", ""},
      {"evil\\nbatch: forged", "refused: the name holds a line feed (\\n)" + rename_folder},
  };
  EXPECT_EQ(got, expected);
  fs::remove_all(dir);
}

}  // namespace
