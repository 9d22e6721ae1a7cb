// What a grade run says: a terminal table and a JSON record.
#pragma once

#include "shadelab/grader/grade.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <ostream>

namespace shadelab::grader {

nlohmann::json comparisonJson(const Comparison& comparison);
nlohmann::json toleranceJson(const Tolerance& tolerance);

void printTable(const GradeRun& run, std::ostream& out);
nlohmann::json toJson(const GradeRun& run);
// Atomic: the file is complete or absent.
void writeJsonReport(const GradeRun& run, const std::filesystem::path& file);

}  // namespace shadelab::grader
