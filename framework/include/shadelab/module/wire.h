// Framework internals: students need not read this.
// The byte encoding of the exercise API's argument and result types, for calls
// that cross a process boundary (the unit-test proxy, shadelab/module/remote.h).
// Both ends are built from the same headers, so a trivially copyable type
// travels as its bytes; types holding vectors travel field by field. Decoding
// never trusts a length: a count larger than the bytes left is an error, so a
// malformed message cannot make the reader allocate more than it was sent.
#pragma once

#include "shadelab/api/ex01_color.h"
#include "shadelab/api/ex02_lighting.h"
#include "shadelab/api/ex03_texture.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace shadelab::wire {

class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Writer {
 public:
  void bytes(const void* data, std::size_t n) { out_.append(static_cast<const char*>(data), n); }
  std::string& str() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const char* data, std::size_t n) : at_(data), end_(data + n) {}
  void bytes(void* into, std::size_t n) {
    if (n > left()) throw DecodeError("message too short");
    std::memcpy(into, at_, n);
    at_ += n;
  }
  std::size_t left() const { return static_cast<std::size_t>(end_ - at_); }
  void expectEnd() const {
    if (left() != 0) throw DecodeError("message longer than its contents");
  }

 private:
  const char* at_;
  const char* end_;
};

// ---- trivially copyable values: their bytes -------------------------------------

template <typename T>
  requires std::is_trivially_copyable_v<T>
void put(Writer& w, const T& value) {
  w.bytes(&value, sizeof value);
}
template <typename T>
  requires std::is_trivially_copyable_v<T>
void get(Reader& r, T& value) {
  r.bytes(&value, sizeof value);
}
// bool has two valid byte values; anything else would be undefined behaviour.
inline void get(Reader& r, bool& value) {
  std::uint8_t b = 0;
  r.bytes(&b, 1);
  value = b != 0;
}

// ---- containers ------------------------------------------------------------------

template <typename T>
void put(Writer& w, const std::vector<T>& v);
template <typename T>
void get(Reader& r, std::vector<T>& v);

inline void put(Writer& w, const std::string& s) {
  put(w, static_cast<std::uint64_t>(s.size()));
  w.bytes(s.data(), s.size());
}
inline void get(Reader& r, std::string& s) {
  std::uint64_t n = 0;
  get(r, n);
  if (n > r.left()) throw DecodeError("string longer than the message");
  s.resize(n);
  r.bytes(s.data(), n);
}

void put(Writer& w, const Mesh& m);
void get(Reader& r, Mesh& m);
void put(Writer& w, const Texture& t);
void get(Reader& r, Texture& t);
void put(Writer& w, const Texture8& t);
void get(Reader& r, Texture8& t);
void put(Writer& w, const PixelRows& p);
void get(Reader& r, PixelRows& p);

template <typename T>
void put(Writer& w, const std::vector<T>& v) {
  put(w, static_cast<std::uint64_t>(v.size()));
  if constexpr (std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>) {
    w.bytes(v.data(), v.size() * sizeof(T));
  } else {
    for (const T& item : v) put(w, item);
  }
}
template <typename T>
void get(Reader& r, std::vector<T>& v) {
  std::uint64_t n = 0;
  get(r, n);
  if (n > r.left()) throw DecodeError("list longer than the message");  // every item takes >= 1 byte
  if constexpr (std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>) {
    if (n * sizeof(T) > r.left()) throw DecodeError("list longer than the message");
    v.resize(n);
    r.bytes(v.data(), n * sizeof(T));
  } else {
    v.clear();
    v.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) get(r, v.emplace_back());
  }
}

template <typename T, std::size_t N>
  requires(!std::is_trivially_copyable_v<T>)
void put(Writer& w, const std::array<T, N>& a) {
  for (const T& item : a) put(w, item);
}
template <typename T, std::size_t N>
  requires(!std::is_trivially_copyable_v<T>)
void get(Reader& r, std::array<T, N>& a) {
  for (T& item : a) get(r, item);
}

// ---- API structs holding vectors -------------------------------------------------

inline void put(Writer& w, const Mesh& m) {
  put(w, m.primitive), put(w, m.positions), put(w, m.normals), put(w, m.texcoords), put(w, m.colors),
      put(w, m.indices);
}
inline void get(Reader& r, Mesh& m) {
  get(r, m.primitive), get(r, m.positions), get(r, m.normals), get(r, m.texcoords), get(r, m.colors),
      get(r, m.indices);
}
inline void put(Writer& w, const Texture& t) { put(w, t.width), put(w, t.height), put(w, t.texels); }
inline void get(Reader& r, Texture& t) { get(r, t.width), get(r, t.height), get(r, t.texels); }
inline void put(Writer& w, const Texture8& t) { put(w, t.width), put(w, t.height), put(w, t.rgba); }
inline void get(Reader& r, Texture8& t) { get(r, t.width), get(r, t.height), get(r, t.rgba); }
inline void put(Writer& w, const PixelRows& p) {
  put(w, p.width), put(w, p.height), put(w, p.components), put(w, p.alignment), put(w, p.bytes);
}
inline void get(Reader& r, PixelRows& p) {
  get(r, p.width), get(r, p.height), get(r, p.components), get(r, p.alignment), get(r, p.bytes);
}

}  // namespace shadelab::wire
