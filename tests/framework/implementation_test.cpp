// Tests of loading implementation modules (dlopen) and of the headless GL
// context. Needs the modules built (tests/CMakeLists.txt adds the dependency).
#include "shadelab/gl_context.h"
#include "shadelab/implementation.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kModules = fs::path(SHADELAB_BUILD_DIR) / "modules";
const fs::path kSolutions = kModules / "shadelab_solutions.so";
const fs::path kExercises = kModules / "shadelab_exercises.so";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A fresh directory, removed with the object.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("shadelab-implementation-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void expectTableComplete(const Ex01Table& t, const fs::path& module) {
  EXPECT_NE(t.drawParallelogram, nullptr) << module << ": EX1.1 drawParallelogram";
  EXPECT_NE(t.drawColoredMesh3f, nullptr) << module << ": EX1.2 drawColoredMesh3f";
  EXPECT_NE(t.drawColoredMesh3ub, nullptr) << module << ": EX1.3 drawColoredMesh3ub";
  EXPECT_NE(t.setShadeModel, nullptr) << module << ": EX1.4 setShadeModel";
  EXPECT_NE(t.floatToUnorm8, nullptr) << module << ": EX1.5 floatToUnorm8";
  EXPECT_NE(t.unorm8ToFloat, nullptr) << module << ": EX1.6 unorm8ToFloat";
  EXPECT_NE(t.provokingVertex, nullptr) << module << ": EX1.7 provokingVertex";
  EXPECT_NE(t.interpolateSmooth, nullptr) << module << ": EX1.8 interpolateSmooth";
}

// Loads `module`, failing the test (returning null) with the reason if it cannot.
std::unique_ptr<Implementation> loadOrFail(const fs::path& module) {
  try {
    return Implementation::load(module);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "cannot load " << module << ": " << e.what();
    return nullptr;
  }
}

// `load(path)` must throw ImplementationError whose message names the path;
// returns the message.
std::string expectLoadError(const fs::path& path) {
  try {
    Implementation::load(path);
    ADD_FAILURE() << "Implementation::load(" << path << ") did not throw";
  } catch (const ImplementationError& e) {
    EXPECT_TRUE(contains(e.what(), path.string())) << "the message does not name " << path << ": " << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "Implementation::load(" << path << ") threw another exception than ImplementationError: "
                  << e.what();
  }
  return "";
}

// ---- loading the real modules --------------------------------------------------

TEST(Implementation, LoadsSolutions) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "no solutions module (a student kit): " << kSolutions;
  auto impl = loadOrFail(kSolutions);
  ASSERT_TRUE(impl);
  EXPECT_EQ(impl->path(), kSolutions);
  expectTableComplete(impl->ex01(), kSolutions);
  // A math-track call into the module works without a GL context.
  EXPECT_EQ(impl->ex01().floatToUnorm8(0.5f), 128) << "solutions' floatToUnorm8(0.5)";
  EXPECT_EQ(impl->ex01().provokingVertex(PrimitiveKind::Polygon, 5), 0) << "solutions' provokingVertex(Polygon, 5)";
}

TEST(Implementation, LoadsExercises) {
  ASSERT_TRUE(fs::exists(kExercises)) << "no exercises module " << kExercises << ": build it first";
  auto impl = loadOrFail(kExercises);
  ASSERT_TRUE(impl);
  EXPECT_EQ(impl->path(), kExercises);
  expectTableComplete(impl->ex01(), kExercises);
}

// Calls `call`, which must throw NotImplemented naming `tag`. The exception is
// thrown inside the module and caught here in the host, by its own type: this
// is what lets the grader report "not implemented" per scene. Returns false if
// the function did not throw (a student has implemented it).
bool expectNotImplemented(const std::string& tag, const std::function<void()>& call) {
  try {
    call();
  } catch (const NotImplemented& e) {
    EXPECT_EQ(e.function(), tag) << "the stub's NotImplemented names another function";
    EXPECT_TRUE(contains(e.what(), tag) && contains(e.what(), "not implemented"))
        << "what() of the stub " << tag << ": " << e.what();
    return true;
  } catch (const std::exception& e) {
    ADD_FAILURE() << tag << ": the host did not catch the module's exception as shadelab::NotImplemented: "
                  << e.what();
    return true;
  } catch (...) {
    ADD_FAILURE() << tag << ": the host did not catch the module's exception as a std::exception";
    return true;
  }
  return false;
}

TEST(Implementation, StubsThrowNotImplementedAcrossTheModuleBoundary) {
  auto impl = loadOrFail(kExercises);
  ASSERT_TRUE(impl);
  const Ex01Table& t = impl->ex01();
  std::vector<std::string> implemented;
  const auto check = [&](const std::string& tag, const std::function<void()>& call) {
    if (!expectNotImplemented(tag, call)) implemented.push_back(tag);
  };
  check("EX1.5 floatToUnorm8", [&] { t.floatToUnorm8(0.5f); });
  check("EX1.6 unorm8ToFloat", [&] { t.unorm8ToFloat(128); });
  check("EX1.7 provokingVertex", [&] { t.provokingVertex(PrimitiveKind::Triangles, 3); });
  check("EX1.8 interpolateSmooth", [&] { t.interpolateSmooth({1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 0, 0}); });
  // The GL track: a context is current in case these are implemented.
  std::unique_ptr<GlContext> context;
  try {
    context = createHeadlessContext();
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no GL context for the GL-track stubs: " << e.what();
  }
  const Mesh mesh;  // empty: an implementation draws nothing
  const float red[3] = {1, 0, 0};
  check("EX1.1 drawParallelogram", [&] { t.drawParallelogram(red); });
  check("EX1.2 drawColoredMesh3f", [&] { t.drawColoredMesh3f(mesh); });
  check("EX1.3 drawColoredMesh3ub", [&] { t.drawColoredMesh3ub(mesh); });
  check("EX1.4 setShadeModel", [&] { t.setShadeModel(ex01::ShadeModel::Smooth); });
  if (!implemented.empty()) {
    std::string list;
    for (const auto& tag : implemented) list += (list.empty() ? "" : ", ") + tag;
    GTEST_SKIP() << "the exercises module implements " << list << ": the stub checks apply to those unmodified";
  }
}

// Both modules define the same functions (shadelab::ex01::*); each table must
// reach its own module's code, not the first one loaded.
TEST(Implementation, TwoModulesInOneProcessStaySeparate) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "no solutions module (a student kit): " << kSolutions;
  auto exercises = loadOrFail(kExercises);
  auto solutions = loadOrFail(kSolutions);
  ASSERT_TRUE(exercises && solutions);
  EXPECT_NE(&exercises->ex01(), &solutions->ex01()) << "both modules returned the same table";
  EXPECT_EQ(solutions->ex01().floatToUnorm8(1.0f), 255) << "solutions' floatToUnorm8(1)";
  bool threw = false;
  try {
    exercises->ex01().floatToUnorm8(1.0f);
  } catch (const NotImplemented&) {
    threw = true;
  }
  if (!threw) GTEST_SKIP() << "the exercises module implements EX1.5; cannot tell the modules apart by it";
  EXPECT_EQ(solutions->ex01().floatToUnorm8(0.0f), 0) << "solutions' floatToUnorm8 after the exercises' threw";
}

// Fault localisation: one function taken from another module, the rest the module's own.
TEST(Implementation, SubstituteTakesOnlyTheNamedFunctionsFromTheDonor) {
  if (!fs::exists(kSolutions)) GTEST_SKIP() << "no solutions module (a student kit): " << kSolutions;
  auto exercises = loadOrFail(kExercises);
  ASSERT_TRUE(exercises);
  const auto throwsNotImplemented = [](const std::function<void()>& call) {
    try {
      call();
    } catch (const NotImplemented&) {
      return true;
    }
    return false;
  };
  if (!throwsNotImplemented([&] { exercises->ex01().floatToUnorm8(1.0f); }) ||
      !throwsNotImplemented([&] { exercises->ex01().unorm8ToFloat(255); }))
    GTEST_SKIP() << "the exercises module implements EX1.5 or EX1.6: the stubs cannot tell the modules apart";
  EXPECT_THROW(exercises->substitute(Implementation::load(kSolutions), {"EX1.5 floatToUnorm"}), ImplementationError);
  exercises->substitute(Implementation::load(kSolutions), {"EX1.5 floatToUnorm8"});
  EXPECT_EQ(exercises->ex01().floatToUnorm8(1.0f), 255) << "the donor's floatToUnorm8";
  EXPECT_TRUE(throwsNotImplemented([&] { exercises->ex01().unorm8ToFloat(255); })) << "EX1.6 is still the module's";
}

// ---- loading what is not a module ------------------------------------------------

TEST(Implementation, MissingModuleSaysToBuild) {
  const fs::path missing = fs::path(SHADELAB_BUILD_DIR) / "modules" / "shadelab_no_such_module.so";
  const std::string message = expectLoadError(missing);
  EXPECT_TRUE(contains(message, "Build")) << "the message does not say to build it: " << message;
}

TEST(Implementation, TextFileIsNotAModule) {
  TemporaryDirectory dir;
  const fs::path bogus = dir.path() / "bogus.so";
  std::ofstream(bogus) << "this is not a shared library\n";
  expectLoadError(bogus);
}

TEST(Implementation, EmptyFileIsNotAModule) {
  TemporaryDirectory dir;
  const fs::path empty = dir.path() / "empty.so";
  std::ofstream{empty};
  expectLoadError(empty);
}

TEST(Implementation, DirectoryIsNotAModule) {
  TemporaryDirectory dir;
  const fs::path folder = dir.path() / "folder.so";
  fs::create_directories(folder);
  expectLoadError(folder);
}

// A real shared library without shadelab_module_abi: refused, not called into.
TEST(Implementation, ForeignSharedLibraryIsRefused) {
  void* libm = dlopen("libm.so.6", RTLD_NOW | RTLD_LOCAL);
  if (libm == nullptr) GTEST_SKIP() << "no libm.so.6 to try: " << dlerror();
  Dl_info info{};
  const int found = dladdr(dlsym(libm, "cos"), &info);
  if (found == 0 || info.dli_fname == nullptr || !fs::path(info.dli_fname).is_absolute())
    GTEST_SKIP() << "cannot find libm's path";
  const std::string message = expectLoadError(info.dli_fname);
  EXPECT_TRUE(contains(message, "rebuild")) << "the message does not say what to do: " << message;
}

// ---- resolving names -------------------------------------------------------------

TEST(ResolveImplementation, NamesAndPaths) {
  const fs::path modules = "/some/build/modules";
  EXPECT_EQ(resolveImplementation("exercises", modules), modules / "shadelab_exercises.so");
  EXPECT_EQ(resolveImplementation("solutions", modules), modules / "shadelab_solutions.so");
  EXPECT_EQ(resolveImplementation("/srv/submissions/alice.so", modules), fs::path("/srv/submissions/alice.so"));
  const fs::path relative = resolveImplementation("submissions/bob.so", modules);
  EXPECT_TRUE(relative.is_absolute()) << relative;
  EXPECT_EQ(relative, fs::current_path() / "submissions/bob.so");
  // Only the exact names are names: anything else is a path.
  EXPECT_EQ(resolveImplementation("exercises.so", modules), fs::current_path() / "exercises.so");
}

TEST(ResolveImplementation, ResolvedNamesLoad) {
  auto impl = loadOrFail(resolveImplementation("exercises", kModules));
  ASSERT_TRUE(impl);
  EXPECT_EQ(impl->path(), kExercises);
}

// ---- the headless GL context -------------------------------------------------------

// GL_VERSION begins "major.minor"; 0 if it does not parse.
int versionNumber(const std::string& version) {
  int major = 0, minor = 0;
  if (std::sscanf(version.c_str(), "%d.%d", &major, &minor) != 2) return 0;
  return major * 10 + minor;
}

TEST(GlContext, DefaultBackendGivesACompatibilityContext) {
  const char* requested = std::getenv("SHADELAB_GL");
  std::unique_ptr<GlContext> context;
  try {
    context = createHeadlessContext();
  } catch (const GlError& e) {
    FAIL() << "createHeadlessContext() with SHADELAB_GL=" << (requested ? requested : "(unset)") << ": " << e.what();
  }
  ASSERT_TRUE(context);
  const GlInfo& info = context->info();
  if (requested == nullptr || *requested == '\0') {
    EXPECT_EQ(info.backend, "osmesa") << "the default backend is osmesa";
  }
  EXPECT_FALSE(info.renderer.empty()) << "GL_RENDERER is empty";
  EXPECT_FALSE(info.vendor.empty()) << "GL_VENDOR is empty";
  EXPECT_TRUE(contains(info.version, "Compatibility") || versionNumber(info.version) >= 33)
      << "GL_VERSION \"" << info.version << "\" is neither a compatibility profile nor 3.3 or later";
  if (info.backend == "osmesa") {
    EXPECT_TRUE(contains(info.renderer, "llvmpipe") || contains(info.renderer, "softpipe"))
        << "OSMesa renders in software; GL_RENDERER \"" << info.renderer << "\"";
  }
  std::printf("GL: %s | %s | %s | %s\n", info.backend.c_str(), info.version.c_str(), info.renderer.c_str(),
              info.vendor.c_str());
}

TEST(GlContext, ReleaseAndMakeCurrentAgain) {
  std::unique_ptr<GlContext> context;
  try {
    context = createHeadlessContext();
  } catch (const GlError& e) {
    FAIL() << "createHeadlessContext(): " << e.what();
  }
  ASSERT_TRUE(context);
  ASSERT_NE(context->gl().glGetString, nullptr) << "glGetString was not loaded";
  context->release();
  context->makeCurrent();
  const auto* version = reinterpret_cast<const char*>(context->gl().glGetString(GL_VERSION));
  ASSERT_NE(version, nullptr) << "glGetString(GL_VERSION) after makeCurrent returned null";
  EXPECT_EQ(std::string(version), context->info().version);
}

TEST(GlContext, UnknownBackendNameIsAnError) {
  const char* previous = std::getenv("SHADELAB_GL");
  const std::string saved = previous ? previous : "";
  ::setenv("SHADELAB_GL", "vulkan", 1);
  try {
    requestedGlBackend();
    ADD_FAILURE() << "SHADELAB_GL=vulkan was accepted";
  } catch (const GlError& e) {
    EXPECT_TRUE(contains(e.what(), "vulkan") && contains(e.what(), "osmesa") && contains(e.what(), "egl"))
        << e.what();
  }
  if (previous) {
    ::setenv("SHADELAB_GL", saved.c_str(), 1);
  } else {
    ::unsetenv("SHADELAB_GL");
  }
  EXPECT_STREQ(toString(GlBackend::OSMesa), "osmesa");
  EXPECT_STREQ(toString(GlBackend::Egl), "egl");
}

}  // namespace
}  // namespace shadelab
