#include "shadelab/grader/render_caught.h"

#include "shadelab/gl_context.h"
#include "shadelab/student_error.h"

#include <new>

namespace shadelab::grader {

CaughtRender renderCaught(const Scene& scene, const Implementation& impl, std::uint64_t address_space_bytes) {
  CaughtRender r;
  try {
    r.render = renderScene(scene, impl);
    r.outcome = Outcome::Rendered;
  } catch (const NotImplemented& e) {
    r.outcome = Outcome::NotImplemented;
    r.message = e.function() + (e.absent() ? " is not implemented (your sources do not define it with the contract's "
                                             "signature; an older file?)"
                                           : " is not implemented (it still throws NotImplemented)");
  } catch (const StudentError& e) {
    r.outcome = Outcome::StudentError;
    r.message = e.what();
  } catch (const GlError& e) {
    r.outcome = Outcome::FrameworkError;
    r.message = e.what();
  } catch (const std::bad_alloc&) {
    r.outcome = Outcome::OutOfMemory;
    r.message = address_space_bytes > 0 ? "ran out of memory: an allocation failed at the " +
                                              std::to_string(address_space_bytes >> 30) +
                                              " GiB address-space limit (std::bad_alloc)"
                                        : std::string("ran out of memory: an allocation failed (std::bad_alloc)");
  } catch (const std::exception& e) {
    r.outcome = Outcome::StudentError;
    r.message = std::string("exception while rendering: ") + e.what();
  } catch (...) {
    r.outcome = Outcome::StudentError;
    r.message = "student code threw something that is not a std::exception";
  }
  return r;
}

}  // namespace shadelab::grader
