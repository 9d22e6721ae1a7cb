# The reference implementation (instructor only; not in the student kit).
set(SHADELAB_SOLUTION_SOURCES
  01_color/color.cpp
  02_lighting/lighting.cpp
  03_texture/texture.cpp
  04_fog/fog.cpp)
shadelab_add_implementation(shadelab_solutions ${SHADELAB_SOLUTION_SOURCES})

# The same, traced: every declared function it enters is recorded, so that
# `refs update` can write what each scene calls, helpers included
# (framework/module/call_trace_entry.cpp). Used for the references only.
shadelab_add_implementation(shadelab_solutions_traced ${SHADELAB_SOLUTION_SOURCES}
  "${PROJECT_SOURCE_DIR}/framework/module/call_trace_entry.cpp")
target_compile_options(shadelab_solutions_traced PRIVATE -finstrument-functions
  "-finstrument-functions-exclude-file-list=/usr/include,${PROJECT_SOURCE_DIR}/framework/include,call_trace_entry.cpp")
# Its hooks, not glibc's no-op ones of the same name, must receive its calls.
target_link_options(shadelab_solutions_traced PRIVATE -Wl,-Bsymbolic-functions)

# The reference's legitimate code variants, for the acceptance envelopes
# (docs/grading.md, "Envelopes"; grader/include/shadelab/grader/envelope.h):
# the same source with multiply-adds fused, and with float arithmetic in x87
# extended precision (GCC keeps excess precision where its register allocation
# does, so the result is fixed for a given compiler, not across compilers).
# x86 only; `refs update` needs both.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  shadelab_add_implementation(shadelab_solutions_fma ${SHADELAB_SOLUTION_SOURCES})
  target_compile_options(shadelab_solutions_fma PRIVATE -mfma -ffp-contract=fast)
  shadelab_add_implementation(shadelab_solutions_x87 ${SHADELAB_SOLUTION_SOURCES})
  target_compile_options(shadelab_solutions_x87 PRIVATE -mfpmath=387)
endif()

# One module per known mistake: the reference with that one bug (each solution
# file's mistake("Name") tests; docs/mistakes.md).
# The names come from mistakes.json, the catalogue the grader reads, so the two
# cannot drift apart; the e2e test checks that the names the solutions test match it.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mistakes.json")
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/mistakes.json" _mistakes_json)
string(JSON _mistake_count ERROR_VARIABLE _mistakes_error LENGTH "${_mistakes_json}")
if(_mistakes_error)
  message(FATAL_ERROR "solutions/mistakes.json: ${_mistakes_error}")
endif()
add_custom_target(shadelab_mistakes)  # every mistake module, for the tests
# A mistake module compiles again only the solution file that tests its name;
# the other files and the module entries are these objects, compiled once.
# (The files are read at configure time: an edit of a solution file configures again.)
add_library(shadelab_mistake_entries OBJECT ${SHADELAB_MODULE_ENTRY_SOURCES})
set(_solution_objects)
foreach(_source IN LISTS SHADELAB_SOLUTION_SOURCES)
  string(MAKE_C_IDENTIFIER "${_source}" _id)
  add_library(shadelab_solution_objects_${_id} OBJECT ${_source})
  list(APPEND _solution_objects shadelab_solution_objects_${_id})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_source}")
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${_source}" _text_${_id})
endforeach()
foreach(_objects shadelab_mistake_entries ${_solution_objects})
  target_link_libraries(${_objects} PRIVATE shadelab::api shadelab::warnings)
  set_target_properties(${_objects} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
endforeach()
math(EXPR _last "${_mistake_count} - 1")
foreach(_index RANGE ${_last})
  string(JSON mistake MEMBER "${_mistakes_json}" ${_index})
  set(_own)
  set(_shared $<TARGET_OBJECTS:shadelab_mistake_entries>)
  foreach(_source IN LISTS SHADELAB_SOLUTION_SOURCES)
    string(MAKE_C_IDENTIFIER "${_source}" _id)
    string(FIND "${_text_${_id}}" "mistake(\"${mistake}\")" _at)
    if(_at EQUAL -1)
      list(APPEND _shared $<TARGET_OBJECTS:shadelab_solution_objects_${_id}>)
    else()
      list(APPEND _own ${_source})
    endif()
  endforeach()
  if(NOT _own)  # named in no file: the e2e test reports it; the module is the plain reference
    set(_own ${SHADELAB_SOLUTION_SOURCES})
    set(_shared $<TARGET_OBJECTS:shadelab_mistake_entries>)
  endif()
  add_library(shadelab_mistake_${mistake} MODULE ${_own} ${_shared})
  target_link_libraries(shadelab_mistake_${mistake} PRIVATE shadelab::api shadelab::warnings)
  set_target_properties(shadelab_mistake_${mistake} PROPERTIES
    PREFIX "" OUTPUT_NAME "shadelab_mistake_${mistake}"
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/modules"
    CXX_VISIBILITY_PRESET hidden)
  target_compile_definitions(shadelab_mistake_${mistake} PRIVATE SHADELAB_MISTAKE="${mistake}")
  add_dependencies(shadelab_mistakes shadelab_mistake_${mistake})
endforeach()
