# shellfrag_match: calibrates a scene's load to an experiment (shellfrag match). Above sweep
# (it runs its tasks) and imaging (it reads the experiment file); report draws its result.
add_library(shellfrag_match
  src/shell_fractions.cpp
  src/match_objective.cpp
  src/match_interval.cpp
  src/load_range.cpp
  src/load_match.cpp
  src/match_json.cpp)
target_include_directories(shellfrag_match PUBLIC include)
target_link_libraries(shellfrag_match PUBLIC shellfrag_sweep shellfrag_imaging shellfrag_compare shellfrag_core
                      PRIVATE shellfrag_warnings)
