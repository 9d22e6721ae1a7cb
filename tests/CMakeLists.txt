include(GoogleTest)

# shadelab_add_test(NAME SOURCES... [LABELS l...]) — one GoogleTest binary,
# each case registered with ctest (with a timeout) under the given labels.
function(shadelab_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main shadelab::warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}"
    SHADELAB_BUILD_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name}
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

shadelab_add_test(framework_tests
  framework/meshes_test.cpp
  framework/scene_test.cpp
  framework/scene_round_trip_test.cpp
  LABELS framework
  LIBS shadelab::framework tinyobjloader::tinyobjloader)

shadelab_add_test(image_tests
  framework/image_test.cpp
  LABELS framework
  LIBS shadelab::framework)

# Loads the real modules and GL: needs both built first.
shadelab_add_test(implementation_tests
  framework/implementation_test.cpp
  LABELS framework
  LIBS shadelab::framework)
add_dependencies(implementation_tests shadelab_exercises)

# Exercise unit tests: run against the module named by SHADELAB_IMPL (a path),
# by default the solutions (or, in a student kit, the exercises).
if(TARGET shadelab_solutions)
  set(SHADELAB_UNIT_IMPL "${CMAKE_BINARY_DIR}/modules/shadelab_solutions.so")
else()
  set(SHADELAB_UNIT_IMPL "${CMAKE_BINARY_DIR}/modules/shadelab_exercises.so")
endif()
# shadelab_add_unit_test(NAME SOURCES...): one exercise's unit tests (a file per
# function, one program: the grader finds it by name), loading the module at
# SHADELAB_UNIT_IMPL (overridable at run time with SHADELAB_IMPL). The sources
# go in the order of the tags: the test list, and the grader's report, follow it.
function(shadelab_add_unit_test name)
  shadelab_add_test(${name} ${ARGN} LABELS unit LIBS shadelab::framework)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/exercises")  # unit_support.h
  target_compile_definitions(${name} PRIVATE SHADELAB_UNIT_IMPL="${SHADELAB_UNIT_IMPL}")
  add_dependencies(${name} shadelab_exercises)
  if(TARGET shadelab_solutions)
    add_dependencies(${name} shadelab_solutions)
  endif()
endfunction()

shadelab_add_unit_test(ex01_unit_tests
  exercises/ex01_color/float_to_unorm8_test.cpp
  exercises/ex01_color/unorm8_to_float_test.cpp
  exercises/ex01_color/provoking_vertex_test.cpp
  exercises/ex01_color/interpolate_smooth_test.cpp
  exercises/ex01_color/point_square_test.cpp
  exercises/ex01_color/line_stipple_test.cpp
  exercises/ex01_color/gl_track_test.cpp)
shadelab_add_unit_test(ex02_unit_tests
  exercises/ex02_lighting/reflect_test.cpp
  exercises/ex02_lighting/lambert_test.cpp
  exercises/ex02_lighting/specular_test.cpp
  exercises/ex02_lighting/distance_attenuation_test.cpp
  exercises/ex02_lighting/spotlight_factor_test.cpp
  exercises/ex02_lighting/shade_test.cpp
  exercises/ex02_lighting/face_normal_test.cpp
  exercises/ex02_lighting/smooth_normals_test.cpp
  exercises/ex02_lighting/normal_matrix_test.cpp
  exercises/ex02_lighting/color_material_test.cpp
  exercises/ex02_lighting/look_material_test.cpp
  exercises/ex02_lighting/gl_track_test.cpp)
shadelab_add_unit_test(ex03_unit_tests
  exercises/ex03_texture/wrap_index_test.cpp
  exercises/ex03_texture/sample_nearest_test.cpp
  exercises/ex03_texture/sample_bilinear_test.cpp
  exercises/ex03_texture/halve_texture_test.cpp
  exercises/ex03_texture/level_of_detail_test.cpp
  exercises/ex03_texture/sample_texture_test.cpp
  exercises/ex03_texture/nearest_power_of_two_test.cpp
  exercises/ex03_texture/scale_image_test.cpp
  exercises/ex03_texture/lat_long_mapping_test.cpp
  exercises/ex03_texture/reflection_map_test.cpp
  exercises/ex03_texture/texture_environment_test.cpp
  exercises/ex03_texture/cube_map_face_test.cpp
  exercises/ex03_texture/unpack_test.cpp
  exercises/ex03_texture/gl_track_test.cpp)
shadelab_add_unit_test(ex04_unit_tests
  exercises/ex04_fog/fog_coordinate_test.cpp
  exercises/ex04_fog/fog_factor_test.cpp
  exercises/ex04_fog/apply_fog_test.cpp
  exercises/ex04_fog/gl_track_test.cpp)
if(TARGET shadelab_solutions)
  add_dependencies(implementation_tests shadelab_solutions)
endif()

# A hostile implementation for the end-to-end tests (segfault, hang, abort, exit).
# Only exercise 01 misbehaves; exercises 02 to 04 are the untouched stubs.
shadelab_add_implementation(hostile_color modules/hostile_color.cpp
  "${PROJECT_SOURCE_DIR}/exercises/02_lighting/lighting.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")

# The CLI end to end: run serially, each case renders every scene. A variant
# or the shade()-only module grades all 169 scenes, public and held-out: about
# 80 s beside other tests on 2 cores, so more than the default 120 s limit.
shadelab_add_test(cli_tests
  e2e/cli_test.cpp
  e2e/needs_test.cpp
  e2e/terms_test.cpp
  e2e/variants_test.cpp
  e2e/looks_test.cpp
  LABELS e2e
  TIMEOUT 300
  LIBS shadelab::framework)
# Exercise-01 functions that crash and hang the unit-test program itself.
shadelab_add_implementation(hostile_units modules/hostile_units.cpp
  "${PROJECT_SOURCE_DIR}/exercises/02_lighting/lighting.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")
# Modules that hold correct code live in solutions/test_modules/ (instructor
# only: the student kit leaves solutions/ out, and these tests skip there).
if(TARGET shadelab_solutions)
  set(_test_modules "${PROJECT_SOURCE_DIR}/solutions/test_modules")
  # Exercise 02 with only shade() written (what a scene needs, e2e/needs_test.cpp).
  shadelab_add_implementation(shade_only "${_test_modules}/shade_only.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/01_color/color.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")
  # The same with a specular that overflows to Inf (e2e/terms_test.cpp).
  shadelab_add_implementation(specular_overflow "${_test_modules}/shade_only.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/01_color/color.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")
  target_compile_definitions(specular_overflow PRIVATE SHADELAB_SPECULAR_OVERFLOWS)
  # A legitimate variant: exercise 02 written differently (e2e/variants_test.cpp).
  shadelab_add_implementation(variant_lighting "${_test_modules}/variant_lighting.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/01_color/color.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/03_texture/texture.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/04_fog/fog.cpp")
  # More of them, each varying one exercise beside the other two solutions.
  foreach(_variant double fma vectors)  # exercise 02
    shadelab_add_implementation(variant_${_variant} "${_test_modules}/variant_${_variant}.cpp"
      "${PROJECT_SOURCE_DIR}/solutions/01_color/color.cpp"
      "${PROJECT_SOURCE_DIR}/solutions/03_texture/texture.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/04_fog/fog.cpp")
  endforeach()
  shadelab_add_implementation(variant_color "${_test_modules}/variant_color.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/02_lighting/lighting.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/03_texture/texture.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/04_fog/fog.cpp")
  shadelab_add_implementation(variant_texture "${_test_modules}/variant_texture.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/01_color/color.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/02_lighting/lighting.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/04_fog/fog.cpp")
  shadelab_add_implementation(variant_fog "${_test_modules}/variant_fog.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/01_color/color.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/02_lighting/lighting.cpp"
    "${PROJECT_SOURCE_DIR}/solutions/03_texture/texture.cpp")
  # The materials practical answered with the wrong kind of material (e2e/looks_test.cpp).
  shadelab_add_implementation(looks_swapped "${_test_modules}/looks_swapped.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/01_color/color.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")
  # ... and with materials outside its contract.
  shadelab_add_implementation(looks_out_of_range "${_test_modules}/looks_out_of_range.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/01_color/color.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
    "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")
  add_dependencies(cli_tests shade_only specular_overflow looks_swapped looks_out_of_range variant_lighting
    variant_double variant_fma variant_vectors variant_color variant_texture variant_fog)
endif()
add_dependencies(cli_tests shadelab hostile_color hostile_units)
# Exercise-01 functions that forge the unit-test proxy's replies from inside the server.
shadelab_add_implementation(hostile_replies modules/hostile_replies.cpp
  "${PROJECT_SOURCE_DIR}/exercises/02_lighting/lighting.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
  "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")

if(TARGET shadelab_solutions)
  # Each case grades every scene, held-out ones included, with one mistake's
  # module: about a minute alone, more beside the rest of the suite on 2 cores.
  shadelab_add_test(mistakes_tests
    e2e/mistakes_test.cpp
    TIMEOUT 300
    LABELS e2e
    LIBS shadelab::framework shadelab::module_recipe)
  add_dependencies(mistakes_tests shadelab
    shadelab_mistake_NoNlGate shadelab_mistake_ReflectSignFlipped shadelab_mistake_NormalMatrixNotInverse)
  add_dependencies(mistakes_tests shadelab_mistakes)  # every module solutions/mistakes.json names
endif()

shadelab_add_test(oracle_tests
  oracle/ex01_oracle_test.cpp
  oracle/ex01_points_lines_oracle_test.cpp
  oracle/ex02_oracle_test.cpp
  oracle/ex03_oracle_test.cpp
  oracle/ex04_oracle_test.cpp
  LABELS oracle
  LIBS shadelab::grader)
add_dependencies(oracle_tests shadelab_exercises)
if(TARGET shadelab_solutions)
  add_dependencies(oracle_tests shadelab_solutions)
endif()

# The EGL-surfaceless backend (for Mesa >= 25.1, which has no OSMesa) must
# reproduce the same references: every public scene graded through it.
if(TARGET shadelab_solutions)
  add_test(NAME egl.grade_solutions COMMAND shadelab grade --impl solutions --held-out)
  set_tests_properties(egl.grade_solutions PROPERTIES
    ENVIRONMENT "SHADELAB_GL=egl" LABELS "e2e;egl" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "\\(egl, GL [0-9]")
endif()
add_test(NAME gl_backend.unknown_is_a_usage_error COMMAND shadelab render 01_color/parallelogram -o /tmp/x.png)
set_tests_properties(gl_backend.unknown_is_a_usage_error PROPERTIES
  ENVIRONMENT "SHADELAB_GL=vulkan" LABELS e2e TIMEOUT 60
  PASS_REGULAR_EXPRESSION "SHADELAB_GL=vulkan is not a GL backend; use osmesa or egl")

# The grader's comparison model and reports, in process.
shadelab_add_test(grader_tests
  grader/compare_test.cpp
  grader/colour_difference_test.cpp
  grader/envelope_test.cpp
  grader/mistake_naming_test.cpp
  grader/sweep_parameters_test.cpp
  LABELS grader
  LIBS shadelab::grader)
target_include_directories(grader_tests PRIVATE "${PROJECT_SOURCE_DIR}/grader/src")  # sweep/parameters.h
# Grading policy: the built-in defaults equal the shipped and documented ones;
# scenes' "grading" and grading.json read with located errors.
shadelab_add_test(policy_tests
  grader/policy_test.cpp
  grader/tolerance_test.cpp
  LABELS grader
  LIBS shadelab::grader)
# Every declared exercise function has its contract, stub, solution, unit tests and a scene.
shadelab_add_test(declarations_tests
  grader/declarations_test.cpp
  grader/module_recipe_test.cpp
  LABELS grader
  LIBS shadelab::grader)
# Submissions: archives and folders unpacked within bounds, ids, the gradebook's CSV.
shadelab_add_test(submission_tests
  grader/archive_test.cpp
  grader/gradebook_test.cpp
  grader/compile_error_test.cpp
  LABELS grader
  LIBS shadelab::grader LibArchive::LibArchive)
target_include_directories(submission_tests PRIVATE "${PROJECT_SOURCE_DIR}/grader/src")
add_subdirectory(viewer)

# The report folder, its HTML page opened in headless Chromium.
if(TARGET shadelab_solutions)
  shadelab_add_test(report_tests
    e2e/report_test.cpp
    LABELS e2e
    LIBS shadelab::framework)
  add_dependencies(report_tests shadelab shadelab_mistakes)
  # Error against render time on a colour, a lighting and a texture scene (docs/error-vs-time.md).
  shadelab_add_test(sweep_tests
    e2e/sweep_test.cpp
    LABELS e2e
    TIMEOUT 300
    LIBS shadelab::framework)
  add_dependencies(sweep_tests shadelab)
endif()

# The hostile corpus (docs/isolation.md): one module per attack, built from
# modules/hostile.cpp with SHADELAB_HOSTILE_<CASE>; exercises 02 to 04 are the
# reference solutions (the stubs in a student kit), compiled once for all.
if(TARGET shadelab_solutions)
  set(_hostile_rest "${PROJECT_SOURCE_DIR}/solutions/02_lighting/lighting.cpp"
                    "${PROJECT_SOURCE_DIR}/solutions/03_texture/texture.cpp"
                    "${PROJECT_SOURCE_DIR}/solutions/04_fog/fog.cpp")
else()
  set(_hostile_rest "${PROJECT_SOURCE_DIR}/exercises/02_lighting/lighting.cpp"
                    "${PROJECT_SOURCE_DIR}/exercises/03_texture/texture.cpp"
                    "${PROJECT_SOURCE_DIR}/exercises/04_fog/fog.cpp")
endif()
add_library(hostile_common OBJECT ${_hostile_rest} ${SHADELAB_MODULE_ENTRY_SOURCES})
target_link_libraries(hostile_common PRIVATE shadelab::api shadelab::warnings)
set_target_properties(hostile_common PROPERTIES CXX_VISIBILITY_PRESET hidden)
set(SHADELAB_HOSTILE_CASES loop segfault abort stack_overflow alloc_100gb fork_bomb write_outside
    read_reference network print_gigabytes exit_early nan gl_state forge_units env_probe leave_behind)
set(_hostile_modules)
foreach(case IN LISTS SHADELAB_HOSTILE_CASES)
  string(TOUPPER "${case}" _upper)
  add_library(hostile_${case} MODULE modules/hostile.cpp $<TARGET_OBJECTS:hostile_common>)
  target_link_libraries(hostile_${case} PRIVATE shadelab::api shadelab::warnings)
  target_compile_definitions(hostile_${case} PRIVATE SHADELAB_HOSTILE_${_upper}
    SHADELAB_SOURCE_ROOT="${SHADELAB_SOURCE_ROOT}" SHADELAB_BUILD_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(hostile_${case} PROPERTIES
    PREFIX "" OUTPUT_NAME "hostile_${case}"
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/modules"
    CXX_VISIBILITY_PRESET hidden)
  list(APPEND _hostile_modules hostile_${case})
endforeach()

shadelab_add_test(hostile_tests
  e2e/hostile_test.cpp
  LABELS e2e
  LIBS shadelab::framework)
add_dependencies(hostile_tests shadelab ${_hostile_modules} hostile_replies hostile_units)
if(TARGET shadelab_solutions)
  add_dependencies(hostile_tests shadelab_solutions)
endif()

# The term and mistake images and the envelopes (refs/terms, refs/mistakes,
# refs/envelopes) agree with the solutions: hundreds of renders each (the
# envelopes 8 per scene), so one CLI call per kind and exercise, which ctest
# runs side by side. Timings (refs/timings.json) only need one per scene.
if(TARGET shadelab_solutions)
  file(GLOB _exercise_dirs LIST_DIRECTORIES true RELATIVE "${PROJECT_SOURCE_DIR}/exercises"
       "${PROJECT_SOURCE_DIR}/exercises/[0-9][0-9]_*")
  foreach(kind IN ITEMS terms mistakes envelopes timings)
    foreach(exercise IN LISTS _exercise_dirs)
      if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/exercises/${exercise}")
        add_test(NAME refs.check_${kind}.${exercise}
                 COMMAND shadelab refs check --only ${kind} --scenes "${exercise}/*")
        set_tests_properties(refs.check_${kind}.${exercise} PROPERTIES LABELS e2e TIMEOUT 900)
      endif()
    endforeach()
  endforeach()
endif()

# Batch grading end to end: a small class with good, stub, buggy, broken and
# hostile submissions; a killed and resumed run; shards and their merge.
if(TARGET shadelab_solutions)
  shadelab_add_test(batch_tests
    e2e/batch_test.cpp
    LABELS e2e
    TIMEOUT 600
    LIBS shadelab::framework shadelab::module_recipe)
  add_dependencies(batch_tests shadelab shadelab_exercises ex01_unit_tests ex02_unit_tests ex03_unit_tests
    ex04_unit_tests)
endif()

# The student kit (shadelab kit) builds and passes its own tests on its own.
# Only meaningful in the instructor's repository: a kit does not test itself.
if(TARGET shadelab_solutions)
  add_test(NAME kit.builds_and_passes_its_own_tests
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/kit/check_kit.sh" $<TARGET_FILE:shadelab> "${PROJECT_SOURCE_DIR}")
  # COST: the longest test (a whole build of the kit, ~15 min) starts first, so
  # that the rest of the suite runs beside it instead of after it (a fresh CI
  # clone has no timing history for ctest to order by).
  set_tests_properties(kit.builds_and_passes_its_own_tests PROPERTIES LABELS kit TIMEOUT 3000 COST 100000)
endif()

# GitHub Classroom's workflow from `shadelab kit --classroom` (docs/classroom.md).
add_test(NAME kit.classroom_workflow
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/kit/check_classroom.py" $<TARGET_FILE:shadelab> "${PROJECT_SOURCE_DIR}")
set_tests_properties(kit.classroom_workflow PROPERTIES LABELS kit TIMEOUT 600 SKIP_RETURN_CODE 77)

# A shell script that grades with the solutions (the instructor's repository
# only): check.sh SHADELAB REPOSITORY_ROOT, exit 77 when it must skip.
function(shadelab_add_grading_script_test name script)
  if(TARGET shadelab_solutions)
    add_test(NAME ${name}
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/${script}" $<TARGET_FILE:shadelab> "${PROJECT_SOURCE_DIR}")
    set_tests_properties(${name} PROPERTIES LABELS e2e TIMEOUT 900 SKIP_RETURN_CODE 77)
  endif()
endfunction()

# Slurm for real: a single-node cluster started by the test, the repository's
# job array over a class in 3 shards (docs/batch.md). Skipped without slurm-wlm.
shadelab_add_grading_script_test(batch.slurm_job_array batch/check_slurm.sh)

# The student container's files (docs/container.md); also in a kit.
add_test(NAME kit.container_files
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/kit/check_container.py" "${PROJECT_SOURCE_DIR}")
set_tests_properties(kit.container_files PROPERTIES LABELS kit TIMEOUT 60)

# Gradescope's autograder from `shadelab export gradescope`, in Gradescope's
# layout (docs/gradescope.md). It grades four uploads with `batch`.
shadelab_add_grading_script_test(gradescope.autograder_in_its_layout gradescope/check_gradescope.sh)

# The repository stands alone: no comment or document cites notes outside it,
# and every docs/<name>.md named in a comment or a document exists. Also in a kit.
add_test(NAME docs.no_references_outside_the_repository
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(docs.no_references_outside_the_repository PROPERTIES LABELS docs TIMEOUT 60)
