// Types shared by the framework and the exercise code. Students may read this.
#pragma once

#include <glm/glm.hpp>

#include <stdexcept>
#include <string>

namespace shadelab {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using Mat3 = glm::mat3;
using Mat4 = glm::mat4;
using Color3 = glm::vec3;  // linear RGB, components nominally in [0,1]
using Color4 = glm::vec4;  // RGBA

// Thrown by every stub. The grader reports the scene that needs this function as
// "not implemented" (0 points) and still grades every other scene. `absent`:
// the module's sources do not define the function at all (the framework's
// stand-in throws it).
// Default visibility: the host catches what a module throws.
class __attribute__((visibility("default"))) NotImplemented : public std::logic_error {
 public:
  explicit NotImplemented(const std::string& function, bool absent = false)
      : std::logic_error(function + (absent ? " is not defined in the sources" : " is not implemented yet")),
        function_(function),
        absent_(absent) {}
  const std::string& function() const { return function_; }
  bool absent() const { return absent_; }

 private:
  std::string function_;
  bool absent_ = false;
};

}  // namespace shadelab
