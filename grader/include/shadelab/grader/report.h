// What a grade run says, in every form its readers want:
//   a terminal table (students), results.json (tools), junit.xml (CI),
//   gradescope.json (Gradescope's results.json format) and index.html (a
//   self-contained folder that opens from disk).
#pragma once

#include "shadelab/grader/grade.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <ostream>
#include <string>

namespace shadelab::grader {

nlohmann::json comparisonJson(const Comparison& comparison);
nlohmann::json toleranceJson(const Tolerance& tolerance);

void printTable(const GradeRun& run, std::ostream& out);
nlohmann::json toJson(const GradeRun& run);
// Atomic: the file is complete or absent.
void writeJsonReport(const GradeRun& run, const std::filesystem::path& file);

std::string junitXml(const GradeRun& run);
nlohmann::json gradescopeJson(const GradeRun& run);
// Markdown for CI pages ($GITHUB_STEP_SUMMARY): points per exercise, the tasks
// to fix first, the scenes that do not pass and why.
std::string markdownSummary(const GradeRun& run);
// index.html; image paths are relative to `report_dir`, where grade() wrote them.
std::string htmlReport(const GradeRun& run, const std::filesystem::path& report_dir);

// report_dir/{results.json, junit.xml, gradescope.json, index.html}, each atomic.
void writeReportFolder(const GradeRun& run, const std::filesystem::path& report_dir);

// What built and ran this grader, for every report: "GCC 12.2.0", the renderer.
std::string compilerDescription();

}  // namespace shadelab::grader
