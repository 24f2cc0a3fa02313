# shellfrag_core: what every module shares and nothing else: error types, version stamp,
# atomic file output, name suggestions, validated TOML configuration.
find_package(tomlplusplus 3 REQUIRED)

add_library(shellfrag_core
  src/atomic_file.cpp
  src/backslash_quoted.cpp
  src/config.cpp
  src/csv_text.cpp
  src/display_text.cpp
  src/errors.cpp
  src/file_guards.cpp
  src/json_value.cpp
  src/json_writer.cpp
  src/memory_budget.cpp
  src/nearest_name.cpp
  src/number_text.cpp
  src/printf_text.cpp
  src/utf8.cpp
  src/version.cpp
  src/whole_number.cpp
  src/sha256.cpp
  ${SHELLFRAG_VERSION_CPP})
add_dependencies(shellfrag_core shellfrag_version_info)
target_include_directories(shellfrag_core PUBLIC include)
target_link_libraries(shellfrag_core PRIVATE tomlplusplus::tomlplusplus shellfrag_warnings)
