// gradebook.csv (internal to the batch grader): one row per student, a column
// pair per exercise, written as RFC 4180 CSV that a spreadsheet opens safely.
//   student,status,<exercise>,<exercise>_max,...,total,max_total,submission_hash
// Lines end in LF (RFC 4180 names CRLF; spreadsheets, Python's csv and the
// Unix tools all read LF, and the file stays diff-friendly). A field holding a
// comma, a double quote, CR or LF is quoted, its quotes doubled; a field that
// starts with '=', '+', '-', '@', a tab or CR gets a leading apostrophe, so a
// spreadsheet shows it as text instead of running it as a formula.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shadelab::grader::detail {

struct GradebookRow {
  std::string student;  // the id as shown: printable(id), so no control character reaches the file
  std::string status;   // graded, compile error, refused: ..., not graded: ...
  bool graded = true;   // false: the points and hash cells are left empty
  std::map<std::string, std::pair<double, double>> exercises;  // points, max
  double points = 0, max_points = 0;
  std::string hash;
};

// One field, neutralised and quoted as above.
std::string csvField(std::string_view text);

// The whole file: the header, then the rows sorted by student; the exercise
// columns are every exercise any graded row has (0 where a row lacks one).
std::string gradebookCsv(std::vector<GradebookRow> rows);

}  // namespace shadelab::grader::detail
