# shellfrag_report: what is drawn and assembled for people to read. Plots are drawn by gnuplot
# (a separate program, run on a script: no plotting code of our own); report.html and
# report.json are assembled from sections that the modules with the data build.
add_library(shellfrag_report
  src/criticality_section.cpp
  src/criticality_files.cpp
  src/paper_section.cpp
  src/gnuplot_figure.cpp
  src/html.cpp
  src/numerics_section.cpp
  src/numerics_files.cpp)
target_include_directories(shellfrag_report PUBLIC include)
target_link_libraries(shellfrag_report PUBLIC shellfrag_compare shellfrag_io shellfrag_core PRIVATE shellfrag_warnings)
# Issue 6: the experiment-versus-model report (`shellfrag report`).
target_sources(shellfrag_report PRIVATE
  src/base64.cpp
  src/report_document.cpp
  src/report_inputs.cpp
  src/sample_fits.cpp
  src/summary_section.cpp
  src/fit_table_section.cpp
  src/mass_distribution_section.cpp
  src/rescaled_section.cpp
  src/diagnostics_section.cpp
  src/scan_overlays_section.cpp
  src/provenance_section.cpp
  src/match_section.cpp
  src/report_assembly.cpp
  src/report_request_check.cpp)
# The match section reads match.json and the runs it names through match/.
target_link_libraries(shellfrag_report PUBLIC shellfrag_match)
# The overlay thumbnails are shrunk by imaging/ (report never sees OpenCV).
target_link_libraries(shellfrag_report PUBLIC shellfrag_imaging)
