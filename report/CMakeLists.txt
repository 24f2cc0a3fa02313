# shellfrag_report: what is drawn and assembled for people to read. Plots are drawn by gnuplot
# (a separate program, run on a script: no plotting code of our own); report.html and
# report.json are assembled from sections that the modules with the data build.
add_library(shellfrag_report
  src/criticality_section.cpp
  src/gnuplot_figure.cpp
  src/html.cpp)
target_include_directories(shellfrag_report PUBLIC include)
target_link_libraries(shellfrag_report PUBLIC shellfrag_compare shellfrag_core PRIVATE shellfrag_warnings)
