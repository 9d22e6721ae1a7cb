#include "batch/gradebook.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace shadelab::grader::detail {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

}  // namespace

std::string csvField(std::string_view text) {
  std::string field(text);
  if (!field.empty() && std::string_view("=+-@\t\r").find(field[0]) != std::string_view::npos) field.insert(0, 1, '\'');
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string quoted = "\"";
  for (const char c : field) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string gradebookCsv(std::vector<GradebookRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.student < b.student; });
  std::set<std::string> exercises;
  for (const auto& r : rows)
    for (const auto& [name, pm] : r.exercises) exercises.insert(name);
  std::string csv = "student,status";
  for (const auto& e : exercises) csv += "," + csvField(e) + "," + csvField(e + "_max");
  csv += ",total,max_total,submission_hash\n";
  for (const auto& r : rows) {
    csv += csvField(r.student) + "," + csvField(r.status);
    for (const auto& e : exercises) {
      const auto it = r.exercises.find(e);
      if (!r.graded) csv += ",,";
      else if (it == r.exercises.end()) csv += ",0,0";
      else csv += "," + number(it->second.first) + "," + number(it->second.second);
    }
    csv += r.graded ? "," + number(r.points) + "," + number(r.max_points) + "," + csvField(r.hash) : ",,,";
    csv += "\n";
  }
  return csv;
}

}  // namespace shadelab::grader::detail
