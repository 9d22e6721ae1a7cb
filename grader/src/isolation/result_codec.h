// Worker results as bytes (internal): from a scene child to the engine, and
// from the sandboxed engine to the trusted parent. Decoding never trusts a
// length: bytes from student processes may be anything.
#pragma once

#include "shadelab/grader/worker.h"

#include <string>
#include <vector>

namespace shadelab::grader::detail {

// Appends one result's record to `out`.
void encodeResult(std::string& out, const WorkerResult& r);
// Throws std::runtime_error when `bytes` does not start with a well-formed record.
WorkerResult decodeResult(const std::string& bytes);

// A whole run's results as one blob.
std::string encodeResults(const std::vector<WorkerResult>& results);
// Throws std::runtime_error when the blob is truncated or does not hold `count` results.
std::vector<WorkerResult> decodeResults(const std::string& blob, std::size_t count);

}  // namespace shadelab::grader::detail
