# shadelab_add_implementation(NAME SOURCES...)
# Builds one implementation (the student's exercises/ or the instructor's
# solutions/) as a dlopen-able module. Its gl* symbols stay undefined and bind
# to whatever GL library the host loaded (docs/architecture.md §2).
function(shadelab_add_implementation name)
  add_library(${name} MODULE ${ARGN} ${SHADELAB_MODULE_ENTRY_SOURCES})
  target_link_libraries(${name} PRIVATE shadelab::api shadelab::warnings)
  set_target_properties(${name} PROPERTIES
    PREFIX "" OUTPUT_NAME "${name}"
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/modules"
    CXX_VISIBILITY_PRESET hidden)
endfunction()
