# libFuzzer targets (issue 16), built only with -DCDECOM_FUZZ=ON and clang, in their own build
# directory (scripts/fuzz uses build-fuzz). The whole project is then compiled with ASan, UBSan
# and fuzzer coverage (top-level CMakeLists.txt), so findings inside cdecom's libraries show.
function(cdecom_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  cdecom_warnings(${name})
  set_property(GLOBAL APPEND PROPERTY CDECOM_FUZZERS ${name})
endfunction()

foreach(ext obj off ply stl)
  cdecom_add_fuzzer(fuzz_mesh_${ext} fuzz_mesh_reader.cpp cdecom::io)
  target_compile_definitions(fuzz_mesh_${ext} PRIVATE CDECOM_FUZZ_EXT=".${ext}")
endforeach()
cdecom_add_fuzzer(fuzz_arm_json fuzz_arm_json.cpp cdecom::io)
cdecom_add_fuzzer(fuzz_config_csv fuzz_config_csv.cpp cdecom::io)
cdecom_add_fuzzer(fuzz_scene_json fuzz_scene_json.cpp cdecom::io)
cdecom_add_fuzzer(fuzz_query fuzz_query.cpp cdecom::core)
get_property(_fuzzers GLOBAL PROPERTY CDECOM_FUZZERS)
add_custom_target(fuzzers DEPENDS ${_fuzzers})
