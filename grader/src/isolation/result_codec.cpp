// The scene workers' answers as bytes: a length-prefixed binary record per
// result. The bytes come from a process that ran student code, so decoding
// checks every length against what is left and keeps only declared call tags.
#include "isolation/result_codec.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace shadelab::grader::detail {

namespace {

class Writer {
 public:
  template <typename T> void pod(const T& v) { out_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void str(const std::string& s) { pod<std::uint64_t>(s.size()); out_.append(s); }
  void floats(const std::vector<float>& v) {
    pod<std::uint64_t>(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  }
  std::string& bytes() { return out_; }
 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t at = 0) : bytes_(bytes), at_(at) {}
  template <typename T> T pod() { T v{}; take(&v, sizeof v); return v; }
  std::string str() { std::string s(checked(pod<std::uint64_t>(), 1), '\0'); take(s.data(), s.size()); return s; }
  std::vector<float> floats() {
    std::vector<float> v(checked(pod<std::uint64_t>(), sizeof(float)));
    take(v.data(), v.size() * sizeof(float));
    return v;
  }
  std::size_t at() const { return at_; }
 private:
  void take(void* to, std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error("truncated worker result");
    std::memcpy(to, bytes_.data() + at_, n);
    at_ += n;
  }
  std::size_t checked(std::uint64_t n, std::size_t size) const {
    if (n > (bytes_.size() - at_) / size) throw std::runtime_error("corrupt worker result");
    return static_cast<std::size_t>(n);
  }
  const std::string& bytes_;
  std::size_t at_;
};

void encode(Writer& w, const WorkerResult& r) {
  w.pod(static_cast<int>(r.outcome));
  w.str(r.message);
  w.pod(r.render.milliseconds);
  w.pod(r.render.cpu_milliseconds);
  w.str(r.render.gl.backend); w.str(r.render.gl.version); w.str(r.render.gl.renderer); w.str(r.render.gl.vendor);
  w.pod<std::uint64_t>(r.render.gl_errors.size());
  for (const auto& e : r.render.gl_errors) w.str(e);
  w.pod(r.render.numeric);
  w.pod(r.render.image.width); w.pod(r.render.image.height);
  w.floats(r.render.image.pixels);
  w.pod<std::uint64_t>(r.called.size());
  for (const auto& c : r.called) w.str(c);
  w.pod<std::uint64_t>(r.render.looks.size());
  for (const auto& l : r.render.looks) w.pod(l);
}

WorkerResult decode(Reader& in) {
  WorkerResult r;
  const int outcome = in.pod<int>();
  if (outcome < 0 || outcome > static_cast<int>(Outcome::OutOfMemory)) throw std::runtime_error("corrupt worker result");
  r.outcome = static_cast<Outcome>(outcome);
  r.message = in.str();
  r.render.milliseconds = in.pod<double>();
  r.render.cpu_milliseconds = in.pod<double>();
  r.render.gl.backend = in.str(); r.render.gl.version = in.str(); r.render.gl.renderer = in.str(); r.render.gl.vendor = in.str();
  const auto errors = in.pod<std::uint64_t>();
  if (errors > 4096) throw std::runtime_error("corrupt worker result");
  for (auto n = errors; n > 0; --n) r.render.gl_errors.push_back(in.str());
  r.render.numeric = in.pod<NumericIssues>();
  r.render.image.width = in.pod<int>(); r.render.image.height = in.pod<int>();
  r.render.image.pixels = in.floats();
  if (r.render.image.width < 0 || r.render.image.height < 0 ||
      r.render.image.pixels.size() != std::size_t(r.render.image.width) * r.render.image.height * 4)
    throw std::runtime_error("truncated worker result");
  const auto calls = in.pod<std::uint64_t>();
  if (calls > 256) throw std::runtime_error("corrupt worker result");
  static const std::vector<std::string> declared = declaredFunctions();
  for (auto n = calls; n > 0; --n)
    if (std::string c = in.str(); std::find(declared.begin(), declared.end(), c) != declared.end()) r.called.push_back(c);
  const auto looks = in.pod<std::uint64_t>();
  if (looks > 64) throw std::runtime_error("corrupt worker result");
  for (auto n = looks; n > 0; --n) {
    const auto look = in.pod<LookMaterial>();
    // The look's value, like every value here, is the worker's word: only a declared one is kept.
    if (static_cast<int>(look.look) >= 0 && look.look <= MaterialLook::Clay) r.render.looks.push_back(look);
  }
  return r;
}

}  // namespace

void encodeResult(std::string& out, const WorkerResult& r) {
  Writer w;
  encode(w, r);
  out += w.bytes();
}

WorkerResult decodeResult(const std::string& bytes) {
  Reader in(bytes);
  return decode(in);
}

std::string encodeResults(const std::vector<WorkerResult>& results) {
  Writer w;
  w.pod<std::uint64_t>(0x31525753u);  // "SWR1"
  w.pod<std::uint64_t>(results.size());
  for (const auto& r : results) encode(w, r);
  return std::move(w.bytes());
}

std::vector<WorkerResult> decodeResults(const std::string& blob, std::size_t count) {
  Reader in(blob);
  if (in.pod<std::uint64_t>() != 0x31525753u) throw std::runtime_error("the sandboxed worker sent no results");
  if (in.pod<std::uint64_t>() != count) throw std::runtime_error("the sandboxed worker sent the wrong number of results");
  std::vector<WorkerResult> results;
  for (std::size_t i = 0; i < count; ++i) results.push_back(decode(in));
  if (in.at() != blob.size()) throw std::runtime_error("the sandboxed worker sent more than its results");
  return results;
}

}  // namespace shadelab::grader::detail
